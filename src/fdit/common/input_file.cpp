#include "fdit/common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "fdit/common/input_error.h"

namespace fdit {

std::string specialFileKind(mode_t mode) {
  if (S_ISREG(mode)) return "";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

FileHandle openInputFile(const std::string& path, const std::string& what) {
  // O_NONBLOCK: opening a FIFO without a writer returns at once instead of waiting for one; the
  // kind is then known from the descriptor itself, so nothing can swap the file in between.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw InputError({path}, "cannot read " + what + ": " + std::strerror(errno));
  struct stat st;
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw InputError({path}, "cannot read " + what + ": " + std::strerror(e));
  }
  const std::string kind = specialFileKind(st.st_mode);
  if (!kind.empty()) {
    ::close(fd);
    throw InputError({path}, "cannot read " + what + ": it is " + kind +
                                 (S_ISDIR(st.st_mode) ? "" : ", not a regular file"));
  }
  // A regular file never blocks; reads go back to the ordinary blocking kind.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::FILE* f = ::fdopen(fd, "rb");
  if (!f) {
    const int e = errno;
    ::close(fd);
    throw InputError({path}, "cannot read " + what + ": " + std::strerror(e));
  }
  return FileHandle(f);
}

}  // namespace fdit
