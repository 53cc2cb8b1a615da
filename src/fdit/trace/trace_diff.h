#pragma once

// Where two runs part: two traces (typically one seed, two planners or two parameter values,
// e.g. `eit` and `fdit`, or `fdit` and `fdit:variant=reference`) compared record by record in
// a planner-neutral form — samples named by their coordinates (FDIT* numbers its valid
// samples differently, as it keeps the invalid ones too), only valid samples, the neighbour
// set of a query but not the steps that found it, no wall-clock field — and their neighbour
// queries matched by (batch, vertex position), so a researcher sees the first decision that
// differs and how much the neighbour sets differ overall. Same seed and sampling give the
// same coordinates bit for bit, which is what makes them a name.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fdit::trace {

struct TraceDiff {
  struct Side {
    std::string planner;
    std::uint64_t records = 0, batches = 0, queries = 0, tree = 0, solutions = 0;
    std::optional<double> final_cost;  // the last solution's
    bool truncated = false;
  };
  Side a, b;
  std::vector<std::string> header;  // what differs in the headers: "seed: 1 -> 2", ...

  // The first record (in sequence order) whose decision fields differ, or where one trace ends.
  struct Divergence {
    std::uint64_t seq = 0;
    std::uint32_t batch = 0;
    std::string what;  // "query 12 at vertex 40: neighbours differ (only in A: 3 7; ...)"
  };
  std::optional<Divergence> first;
  bool exact = false;  // whole records were compared (DiffOptions::exact)

  // Queries both traces made at the same vertex position in the same batch (the last of each).
  std::uint64_t matched_queries = 0, identical_neighbours = 0;
  double mean_jaccard = 1;  // |N_A ∩ N_B| / |N_A ∪ N_B| over the matched queries
  double mean_size_a = 0, mean_size_b = 0;  // neighbours a matched query found
};

struct DiffOptions {
  // Also every other field of every record (the steps of a query with their charges, the
  // counters), wall-clock fields aside: what a change meant to leave a run as it was must
  // keep, record for record.
  bool exact = false;
};

// InputError for a file that is not a trace (as TraceReader); a truncated one is compared as
// far as it goes.
TraceDiff diffTraces(const std::string& a, const std::string& b, const DiffOptions& options = {});

// The comparison as text, one finding a line.
std::string describeDiff(const TraceDiff& diff);

}  // namespace fdit::trace
