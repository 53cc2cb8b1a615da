#pragma once

// Runs files as a campaign grows them: appended one whole line a run and flushed to the disk
// before the next, so an interrupt or a power cut loses no run that had ended; read back for
// `--resume` (a last line the cut left without its end is dropped); joined across shards.

#include <cstddef>
#include <string>
#include <vector>

#include "fdit/bench/benchmark.h"

namespace fdit::bench {

// Appends to `path` (creating it and its folder). Each append() writes the line and its
// newline with one write and waits for the disk (fdatasync). Throws std::runtime_error when
// any of that fails.
class RunsAppender {
 public:
  explicit RunsAppender(std::string path);
  ~RunsAppender();
  RunsAppender(const RunsAppender&) = delete;
  RunsAppender& operator=(const RunsAppender&) = delete;

  void append(const std::string& line);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

struct RunsFileContents {
  std::vector<BenchRun> runs;
  std::vector<int> lines;         // each run's line in the file, 1-based
  std::size_t dropped_bytes = 0;  // of a last line without its newline
};

// Every run of a runs file, in file order. With `repair` (resuming), a last line without its
// newline (a write a power cut stopped) is left out and cut off the file, so appending can go
// on; without, it is left out only when it is not a whole run. Any other line that is not a
// run is an InputError with file and line. A file that does not exist holds no runs.
RunsFileContents readRunsFile(const std::string& path, bool repair);

// Runs files of one campaign (shards, or a run and its resumption) as one list in run-list
// order. InputError, naming files and lines, when a file holds runs of another campaign (or of
// none, when there are several files) or two lines are the same run. One file of runs without
// campaign fields (written before campaigns) is read as it is.
struct MergedRuns {
  std::vector<BenchRun> runs;
  std::size_t expected = 0;          // the campaign's run count, 0 when unknown
  std::vector<std::size_t> missing;  // indices of its runs none of the files holds
};
MergedRuns mergeRunsFiles(const std::vector<std::string>& paths);

}  // namespace fdit::bench
