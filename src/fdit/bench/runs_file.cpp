#include "fdit/bench/runs_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "fdit/bench/bench_record.h"
#include "fdit/common/input_error.h"
#include "fdit/common/limits.h"
#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"

namespace fdit::bench {
namespace fs = std::filesystem;

RunsAppender::RunsAppender(std::string path) : path_(std::move(path)) {
  const fs::path parent = fs::path(path_).parent_path();
  if (!parent.empty()) createOutputFolder(parent.string());
  checkOutputTarget("cannot append to " + path_, path_);
  // O_NONBLOCK: should a FIFO appear at the name after the check, opening it does not wait.
  fd_ = open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NONBLOCK, 0644);
  if (fd_ < 0) throw UsageError("cannot append to " + path_ + ": " + std::strerror(errno));
  struct stat st;
  if (fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd_);
    fd_ = -1;
    throw UsageError("cannot append to " + path_ + ": it is not a regular file");
  }
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
}

RunsAppender::~RunsAppender() {
  if (fd_ >= 0) close(fd_);
}

void RunsAppender::append(const std::string& line) {
  const std::string whole = line + "\n";
  std::size_t done = 0;
  while (done < whole.size()) {
    const ssize_t n = write(fd_, whole.data() + done, whole.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("cannot write to " + path_ + ": " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (fdatasync(fd_) != 0 && errno != EINVAL) {
    throw std::runtime_error("cannot flush " + path_ + " to the disk: " + std::strerror(errno));
  }
}

RunsFileContents readRunsFile(const std::string& path, bool repair) {
  RunsFileContents out;
  std::error_code ec;
  if (!fs::exists(path, ec)) return out;  // a name the file system refuses reads below
  const std::string text = readBoundedFile(path, "the runs file", Limit::kRunsBytes);
  std::size_t whole = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (!repair && whole < text.size()) {
    // Without a repair, a last line without its newline counts when it reads as a run.
    try {
      benchRunFromJson(text.substr(whole));
      whole = text.size();
    } catch (const std::invalid_argument&) {
    }
  }
  out.dropped_bytes = text.size() - whole;
  std::size_t start = 0;
  for (int number = 1; start < whole; ++number) {
    const std::size_t end = std::min(text.find('\n', start), whole);
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      out.runs.push_back(benchRunFromJson(line));
      out.lines.push_back(number);
    } catch (const std::invalid_argument& e) {
      throw InputError(
          {path, number, 0},
          std::string("expected one run as `fdit bench` writes it (") + e.what() + ")");
    }
  }
  if (repair && out.dropped_bytes > 0) fs::resize_file(path, whole);
  return out;
}

MergedRuns mergeRunsFiles(const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::invalid_argument("no runs files to merge");
  MergedRuns merged;
  struct Where {
    std::string file;
    int line;
  };
  std::map<std::size_t, Where> seen;
  std::string id, name;
  Where first_id{"", 0};
  for (const std::string& path : paths) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError({path, 0, 0}, "no such runs file");
    const RunsFileContents contents = readRunsFile(path, false);
    const std::vector<BenchRun>& runs = contents.runs;
    if (runs.empty()) throw InputError({path, 0, 0}, "holds no runs");
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const BenchRun& r = runs[i];
      const int line = contents.lines[i];
      if (r.campaign_id.empty()) {
        if (paths.size() == 1) continue;
        throw InputError({path, line, 0},
                         "this run names no campaign (an older runs file), so it cannot be "
                         "merged with others; read it alone with --from");
      }
      if (id.empty()) {
        id = r.campaign_id;
        name = r.campaign;
        first_id = {path, line};
      } else if (r.campaign_id != id) {
        throw InputError({path, line, 0}, "a run of campaign " + r.campaign + " (id " +
                                              r.campaign_id + "), but " + first_id.file +
                                              " holds campaign " + name + " (id " + id + ")");
      }
      if (!r.index) throw InputError({path, line, 0}, "this run has no index in its campaign");
      const auto [at, fresh] = seen.emplace(*r.index, Where{path, line});
      if (!fresh) {
        throw InputError({path, line, 0}, "run " + std::to_string(*r.index) + " of the campaign (" +
                                              r.problem + " / " + r.planner + ", run " +
                                              std::to_string(r.run) + ") is also run " +
                                              std::to_string(at->second.line) + " of " +
                                              at->second.file + "; shards must not overlap");
      }
      merged.expected = std::max(merged.expected, r.campaign_runs);
    }
    merged.runs.insert(merged.runs.end(), runs.begin(), runs.end());
  }
  if (!id.empty()) {
    std::stable_sort(merged.runs.begin(), merged.runs.end(),
                     [](const BenchRun& a, const BenchRun& b) { return *a.index < *b.index; });
    for (std::size_t i = 0; i < merged.expected; ++i) {
      if (!seen.count(i)) merged.missing.push_back(i);
    }
  }
  return merged;
}

}  // namespace fdit::bench
