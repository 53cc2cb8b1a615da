#pragma once

// Rules that find an interesting query in a trace without knowing its number, for
// `fdit render --pick` and for searching runs for a figure.

#include <cstdint>
#include <optional>
#include <string>

#include "fdit/trace/records/events.h"
#include "fdit/trace/trace_index.h"

namespace fdit::viz {

enum class PickRule {
  kFirstRefined,  // the first query with more than one refinement step
  kMostSteps,     // the query with the most steps (the first of equals)
  kMaxPhiDrop,    // the largest fall of Phi from the first step to the chosen one
};

// "first-refined", "most-steps", "max-phi-drop"; std::invalid_argument otherwise.
PickRule parsePickRule(const std::string& name);
const char* pickRuleName(PickRule rule);
// The names, comma-separated, for help texts and messages.
std::string pickRuleNames();

// How a rule scores one query; higher is better, nullopt when the rule cannot pick it. The
// index's entry of a query scores it the same (it keeps the steps and the Phi drop).
std::optional<double> pickScore(PickRule rule, const trace::QueryEvent& query);
std::optional<double> pickScore(PickRule rule, const trace::TraceIndex::QueryEntry& query);

// The number of the best query of the trace under the rule (the first of equals), or nullopt
// when none qualifies, from the index's query table: no query is read.
std::optional<std::uint64_t> pickQuery(const trace::IndexedTrace& trace, PickRule rule);
// The same by reading every query of the trace from its first record: what the index's
// answer is tested against.
std::optional<std::uint64_t> pickQueryByScan(trace::IndexedTrace& trace, PickRule rule);

}  // namespace fdit::viz
