// `fdit bench --plots` (and `bench merge --plots`): the paper's Fig. 6, in fdit-draw only.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.h"
#include "fdit/bench/benchmark.h"
#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"
#include "fdit/viz/plots/bench_figure.h"

namespace fdit::cli {

// One plot per problem (PNG and SVG), from the runs' solution histories; only the rows
// labelled in `rows` when it names any (ten rows on one plot are more than its colours).
void writeBenchPlots(const std::vector<bench::BenchRun>& all, const std::string& dir,
                     const std::vector<std::string>& rows) {
  std::vector<bench::BenchRun> runs;
  for (const bench::BenchRun& r : all) {
    if (rows.empty() || std::find(rows.begin(), rows.end(), r.planner) != rows.end()) {
      runs.push_back(r);
    }
  }
  for (const std::string& label : rows) {
    if (std::none_of(runs.begin(), runs.end(),
                     [&](const bench::BenchRun& r) { return r.planner == label; })) {
      throw UsageError("--plot-rows: no runs of a row labelled '" + label + "'");
    }
  }
  createOutputFolder(dir);
  for (const std::string& problem : problemsOf(runs)) {
    double limit = 0;
    bool history = false, solved = false;
    std::optional<unsigned> batches;  // the runs' batch limit, when they all share one
    bool same_batches = true;
    for (const bench::BenchRun& r : runs) {
      if (r.problem != problem) continue;
      if (!batches) batches = r.batches;
      same_batches = same_batches && r.batches == *batches;
      limit = std::max(limit, r.time_limit);
      history = history || !r.solutions.empty();
      solved = solved || r.solved;
    }
    if (solved && !history) {
      std::cerr << "fdit bench: " << problem
                << ": the runs hold no solution history (written by an older fdit), so no plot; "
                   "run them again\n";
      continue;
    }
    if (!(limit > 0)) {
      std::cerr << "fdit bench: " << problem << ": the runs record no time limit, so no plot\n";
      continue;
    }
    viz::BenchFigureOptions options;
    options.title = problem;
    if (same_batches && batches) options.batches = *batches;
    const viz::BenchFigure figure(viz::benchSeries(runs, problem), limit, options);
    for (const char* ext : kBenchPlotExtensions) {
      const std::string path = benchPlotPath(dir, problem, ext);
      viz::writeBenchFigure(figure, path);
      std::cout << path << "\n";
    }
  }
}

}  // namespace fdit::cli
