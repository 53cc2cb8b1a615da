#include "fdit/common/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <random>

#include "fdit/common/usage_error.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

std::string randomSuffix() {
  static const char kLetters[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  thread_local std::mt19937_64 rng(std::random_device{}() ^
                                   (static_cast<std::uint64_t>(::getpid()) << 32));
  std::string s(6, 'a');
  for (char& c : s) c = kLetters[rng() % (sizeof kLetters - 1)];
  return s;
}

struct FileId {
  dev_t dev;
  ino_t ino;
  bool operator==(const FileId& o) const { return dev == o.dev && ino == o.ino; }
};

std::optional<FileId> fileId(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return FileId{st.st_dev, st.st_ino};
}

// The path with every existing folder and link resolved, for files that do not exist yet.
std::string resolved(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal().string() : p.string();
}

bool sameFile(const std::string& a, const std::string& b) {
  const auto ia = fileId(a), ib = fileId(b);
  if (ia && ib) return *ia == *ib;
  if (ia || ib) return false;  // one exists, the other does not
  return resolved(a) == resolved(b);
}

}  // namespace

std::string claimTemporaryBeside(const std::string& target) {
  std::error_code ec;
  if (fs::is_directory(target, ec)) {
    throw UsageError("cannot write " + target + ": it is a folder");
  }
  for (int attempt = 0;; ++attempt) {
    std::string name = target + "." + randomSuffix() + ".partial";
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return name;
    }
    if (errno != EEXIST || attempt == 100) {
      throw UsageError("cannot write " + target + ": " + std::strerror(errno));
    }
  }
}

void createOutputFolder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create the folder " + dir + ": " + ec.message());
  if (!fs::is_directory(dir, ec))
    throw UsageError("cannot create the folder " + dir + ": it is a file");
}

void renameOver(const std::string& temporary, const std::string& target) {
  if (std::rename(temporary.c_str(), target.c_str()) != 0) {
    throw UsageError("cannot move " + temporary + " to " + target + ": " + std::strerror(errno));
  }
}

OutputFile::OutputFile(std::string path)
    : path_(std::move(path)), partial_(claimTemporaryBeside(path_)) {
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    const int e = errno;
    std::remove(partial_.c_str());
    throw UsageError("cannot write " + path_ + ": " + std::strerror(e));
  }
}

OutputFile::~OutputFile() {
  if (!committed_) {
    out_.close();
    std::remove(partial_.c_str());
  }
}

void OutputFile::commit() {
  out_.flush();
  out_.close();
  if (!out_) throw UsageError("error while writing " + path_ + ": " + std::strerror(errno));
  renameOver(partial_, path_);
  committed_ = true;
}

void refuseOutputsOverInputs(const std::vector<NamedFile>& outputs,
                             const std::vector<NamedFile>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedFile& out = outputs[i];
    if (out.path.empty()) continue;
    for (const NamedFile& in : inputs) {
      if (in.path.empty() || !sameFile(out.path, in.path)) continue;
      throw UsageError(out.role + " " + out.path + " would replace " + in.role +
                       (in.path == out.path ? "" : " (" + in.path + ")") +
                       "; an output never replaces an input, so choose another name");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (outputs[j].path.empty() || !sameFile(out.path, outputs[j].path)) continue;
      throw UsageError(out.role + " " + out.path + " is also the " + outputs[j].role +
                       " file; give each output a name of its own");
    }
  }
}

}  // namespace fdit
