#pragma once

// Table I as a report: for every problem and planner row of a campaign's runs, the success
// count and the medians of t_init, c_init and c_final, each with its nonparametric confidence
// interval, and each row's c_init against baseline rows (`report: baselines` of a campaign
// file): the change of the median in % and a two-sided Mann–Whitney p. Written as Markdown
// with the runs' provenance (`fdit bench … --report F.md`).
//
// One convention throughout: an unsolved run (or one that did not end with a result) has
// t_init = c_init = c_final = +inf. It stays in every median and in every test, so a row that
// solves less is worse, and a median is inf when half of the runs or more are unsolved.

#include <optional>
#include <string>
#include <vector>

#include "fdit/bench/benchmark.h"
#include "fdit/bench/cost_curves.h"
#include "fdit/bench/rank_test.h"

namespace fdit::bench {

struct ReportOptions {
  std::string title;                   // "" : the campaign's name
  std::vector<std::string> baselines;  // row labels every row's c_init is compared with
  double confidence = 0.99;            // of the medians' intervals
};

// A row's c_init against a baseline's, on the seeds both have (the baseline's runs with the
// row's seeds: 20 of 100 for a 20-run ablation), so both see the same instances.
struct Comparison {
  std::string baseline;
  std::size_t pairs = 0;                   // seeds both rows have
  double row_median = 0, base_median = 0;  // of c_init on those seeds
  std::optional<double> gain;  // 100 (base − row) / base: > 0 is a lower c_init; none if
                               // either median is inf
  RankTest test;               // row's c_init against the baseline's
};

struct ReportRow {
  std::string problem, label, spec;  // spec: planner:name=value,… as the runs give it
  double time_limit = 0;
  int runs = 0, solved = 0, not_ok = 0;  // not_ok: crashed, killed, timed out or failed
  bool interval = false;  // false: too few runs for the confidence; lower = upper = median
  MedianEstimate t_init, c_init, c_final;
  std::vector<Comparison> against;  // one per baseline present for the problem, itself left out
};

// Rows in the order the runs first show each problem and, within it, each label.
std::vector<ReportRow> reportRows(const std::vector<BenchRun>& runs, const ReportOptions& options);

// The whole report: title, provenance (campaigns, machine, commit, start, end, span), the
// convention, a gain overview per baseline (rows × problems) and a table per problem.
std::string reportMarkdown(const std::vector<BenchRun>& runs, const ReportOptions& options);

}  // namespace fdit::bench
