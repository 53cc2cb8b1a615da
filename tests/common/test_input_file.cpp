// Issue 22, finding 2: an input is read only when it is a regular file; a FIFO that nobody
// writes to blocked `trace info`, `scene check`, `render` and a URDF's scene for ever.

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "fdit/common/input_error.h"
#include "fdit/common/input_file.h"
#include "fdit/common/limits.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

std::string errorOf(const std::string& path) {
  try {
    readBoundedFile(path, "the scene file");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, AFifoIsRefusedAtOnceWithoutWaitingForAWriter) {
  const fs::path fifo = fs::temp_directory_path() / ("fdit-input-fifo-" + std::to_string(getpid()));
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(errorOf(fifo.string()),
            fifo.string() + ": cannot read the scene file: it is a FIFO, not a regular file");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  EXPECT_THROW(readBoundedFile(fifo.string(), "the runs file", Limit::kRunsBytes), InputError);
  fs::remove(fifo);
}

TEST(InputFile, ADeviceASocketOrAFolderIsNamedAsSuch) {
  EXPECT_EQ(errorOf("/dev/zero"),
            "/dev/zero: cannot read the scene file: it is a character device, not a regular file");
  EXPECT_NE(errorOf("/tmp").find("cannot read the scene file: it is a folder"), std::string::npos);
  const fs::path sock = fs::temp_directory_path() / ("fdit-input-sock-" + std::to_string(getpid()));
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", sock.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  // A socket cannot be opened like a file at all: the error says why, in one line.
  EXPECT_NE(errorOf(sock.string()).find(sock.string() + ": cannot read the scene file: "),
            std::string::npos);
  ::close(fd);
  fs::remove(sock);
}

TEST(InputFile, ARegularFileThroughALinkReadsWhole) {
  const fs::path dir = fs::temp_directory_path() / ("fdit-input-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "a.txt") << "dimension: 2\n";
  fs::create_symlink(dir / "a.txt", dir / "link.txt");
  EXPECT_EQ(readBoundedFile((dir / "link.txt").string(), "x"), "dimension: 2\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fdit
