#pragma once

// One benchmark run as a JSON line: what `fdit plan --json` prints, plus the `label` that
// `fdit bench` adds (its --out files hold one such line per run). Read back by `fdit bench
// --from`, so tables and plots can be redrawn without planning again.

#include <string>
#include <vector>

#include "fdit/bench/benchmark.h"

namespace fdit::bench {

// std::invalid_argument saying which field is missing or of the wrong type. `label` (or, when
// absent, `planner`) names the planner; `scene` the problem.
BenchRun benchRunFromJson(const std::string& line);

// Every run of a file of such lines (blank lines skipped); InputError with file and line.
std::vector<BenchRun> readBenchRuns(const std::string& path);

}  // namespace fdit::bench
