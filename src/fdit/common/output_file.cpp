#include "fdit/common/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <tuple>

#include "fdit/common/input_file.h"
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

// What decides whether two names are one file: an existing file by device and inode (so
// through symbolic and hard links), a name not yet taken by its path with every existing
// folder and link resolved.
struct FileKey {
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string resolved;
  bool operator<(const FileKey& o) const {
    return std::tie(exists, dev, ino, resolved) < std::tie(o.exists, o.dev, o.ino, o.resolved);
  }
};

FileKey keyOf(const std::string& path) {
  FileKey k;
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) {
    k.exists = true;
    k.dev = st.st_dev;
    k.ino = st.st_ino;
    return k;
  }
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  k.resolved = ec ? fs::absolute(path).lexically_normal().string() : p.string();
  return k;
}

// What is at `path` when it is there but is no regular file ("a FIFO", ...), through links;
// "" for a regular file or nothing at all.
std::string specialKindAt(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return "";
  return specialFileKind(st.st_mode);
}

// ".<6 letters>.partial": what claimTemporaryBeside adds to a target's name.
constexpr std::size_t kTemporarySuffix = 15;

}  // namespace

void checkOutputTarget(const std::string& label, const std::string& path) {
  const std::string kind = specialKindAt(path);
  if (kind == "a folder") throw UsageError(label + ": it is a folder");
  if (!kind.empty()) {
    throw UsageError(label + ": it is " + kind +
                     ", not a regular file; an output is a regular file or a name not yet taken");
  }
  const std::size_t name = fs::path(path).filename().string().size();
  if (name + kTemporarySuffix > NAME_MAX) {
    throw UsageError(label + ": its file name has " + std::to_string(name) +
                     " characters; an output's may have at most " +
                     std::to_string(NAME_MAX - kTemporarySuffix) + " (the file system's " +
                     std::to_string(NAME_MAX) + " less the " + std::to_string(kTemporarySuffix) +
                     " of the '.partial' name it is written under first)");
  }
}

std::string claimTemporaryBeside(const std::string& target) {
  // Renaming over a device or a FIFO would replace it (as root, /dev/null itself).
  checkOutputTarget("cannot write " + target, target);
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
  std::map<FileKey, const NamedFile*> read, written;
  for (const NamedFile& in : inputs) {
    if (!in.path.empty()) read.emplace(keyOf(in.path), &in);
  }
  for (const NamedFile& out : outputs) {
    if (out.path.empty()) continue;
    checkOutputTarget(out.role + " " + out.path, out.path);
    const FileKey key = keyOf(out.path);
    if (const auto in = read.find(key); in != read.end()) {
      const NamedFile& i = *in->second;
      throw UsageError(out.role + " " + out.path + " would replace " + i.role +
                       (i.path == out.path ? "" : " (" + i.path + ")") +
                       "; an output never replaces an input, so choose another name");
    }
    const auto [other, fresh] = written.emplace(key, &out);
    if (!fresh) {
      throw UsageError(out.role + " " + out.path + " is also the " + other->second->role +
                       " file; give each output a name of its own");
    }
  }
}

}  // namespace fdit
