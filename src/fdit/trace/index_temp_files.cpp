#include "fdit/trace/index_temp_files.h"

#include <dirent.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>

namespace fdit::trace {

namespace {

constexpr std::string_view kTempTag = ".tmp-";

// The folder and the file name of `path` ("." for a bare name).
std::pair<std::string, std::string> split(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return {".", path};
  return {slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1)};
}

// Whether a process with this PID exists here. EPERM: it does, another user's.
bool alive(long pid) {
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

}  // namespace

std::string indexTempPathFor(const std::string& index_path) {
  return index_path + std::string(kTempTag) + std::to_string(::getpid());
}

std::optional<long> indexTempPid(std::string_view name, std::string_view index_name) {
  if (name.size() <= index_name.size() + kTempTag.size() ||
      name.substr(0, index_name.size()) != index_name ||
      name.substr(index_name.size(), kTempTag.size()) != kTempTag) {
    return std::nullopt;
  }
  const std::string_view digits = name.substr(index_name.size() + kTempTag.size());
  // A PID is positive (kill(0, ...) and kill(-1, ...) would mean a group or every process),
  // written without a leading zero, and fits a pid_t.
  if (digits.size() > 10 || digits[0] == '0') return std::nullopt;
  long pid = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    pid = pid * 10 + (c - '0');
  }
  if (pid > INT_MAX) return std::nullopt;
  return pid;
}

int removeStaleIndexTemps(const std::string& index_path, std::int64_t now_ns) {
  const auto [folder, index_name] = split(index_path);
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return 0;
  int removed = 0;
  while (const dirent* e = ::readdir(dir)) {
    const auto pid = indexTempPid(e->d_name, index_name);
    if (!pid) continue;
    const std::string path = folder + "/" + e->d_name;
    struct stat st;
    if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    const std::int64_t mtime_ns =
        static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    const bool old = now_ns - mtime_ns >= kStaleTempSeconds * 1000000000;
    if ((old || !alive(*pid)) && ::unlink(path.c_str()) == 0) ++removed;
  }
  ::closedir(dir);
  return removed;
}

}  // namespace fdit::trace
