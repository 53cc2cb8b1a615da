#pragma once

// A trace as tidy tables, one CSV file each, one row per thing (`fdit trace export TRACE --csv
// DIR`): what pandas, R or a spreadsheet read in a second, without walking nested JSON.
//
//   run.csv         one row: planner, seed, scene, limits, and the end record's counters
//   batches.csv     batch, iteration, k, radius, informed_measure, best_cost, added, pruned, ...
//   samples.csv     id, batch (added in), valid, pruned_batch (empty: never pruned), x0 .. x{n-1}
//   queries.csv     query, batch, iteration, vertex, k, elliptical, steps, chosen_step,
//                   neighbours (how many), x0 .. x{n-1} (the vertex)
//   steps.csv       query, step, chosen, negatives, positives, phi, model, radius, along_scale,
//                   across_scale, v0.., axis0.., direction0.., resultant0..
//   charges.csv     query, step, id, sign, distance, metric_distance, force0..
//   neighbours.csv  query, id: each query's final neighbour set
//   tree.csv        seq, iteration, batch, kind, parent, child, old_parent, edge_cost,
//                   cost_to_come
//   solutions.csv   solution (1: the first found), iteration, batch, cost, first, waypoints,
//                   path (sample ids, space-separated), wall_time
//
// Steps and charges count from 0, as the trace does. Numbers are written so they read back to
// the same double (shortest round-trip form); infinity is "inf", a missing sample id is empty,
// booleans are true and false. Wall-clock values stay in columns whose names end in "time", as
// in the trace, so a script can drop them to compare runs. A summary trace (no charge sets)
// gives a charges.csv with its header only.

#include <cstdint>
#include <string>
#include <vector>

namespace fdit::trace {

struct CsvTable {
  std::string path;
  std::uint64_t rows = 0;
};

struct CsvExport {
  std::vector<CsvTable> tables;  // in the order above
  bool truncated = false;        // the trace was cut short; the tables hold its whole records
};

// Reads `trace` once and writes every table into `dir` (created if missing). Each file appears
// only when complete; InputError for a bad trace, std::runtime_error when a file cannot be
// written.
CsvExport exportCsv(const std::string& trace, const std::string& dir);

}  // namespace fdit::trace
