#include "fdit/viz/replay/query_pick.h"

#include <stdexcept>

namespace fdit::viz {
namespace {

struct RuleName {
  PickRule rule;
  const char* name;
};
constexpr RuleName kRules[] = {{PickRule::kFirstRefined, "first-refined"},
                               {PickRule::kMostSteps, "most-steps"},
                               {PickRule::kMaxPhiDrop, "max-phi-drop"}};

}  // namespace

PickRule parsePickRule(const std::string& name) {
  for (const RuleName& r : kRules) {
    if (name == r.name) return r.rule;
  }
  throw std::invalid_argument("unknown pick rule '" + name + "'; expected one of " +
                              pickRuleNames());
}

const char* pickRuleName(PickRule rule) {
  for (const RuleName& r : kRules) {
    if (rule == r.rule) return r.name;
  }
  return "?";
}

std::string pickRuleNames() {
  std::string names;
  for (const RuleName& r : kRules) names += (names.empty() ? "" : ", ") + std::string(r.name);
  return names;
}

namespace {

// `drop`: Phi at the first step minus at the chosen one, read only for a refined query.
std::optional<double> score(PickRule rule, std::size_t steps, double drop) {
  if (steps < 2) return std::nullopt;  // every rule wants a refined query
  switch (rule) {
    case PickRule::kFirstRefined:
      return 0.0;  // all equal: the first wins
    case PickRule::kMostSteps:
      return static_cast<double>(steps);
    case PickRule::kMaxPhiDrop:
      return drop;
  }
  return std::nullopt;
}

// Keeps the best query seen so far; true once the rule needs no more.
struct Best {
  PickRule rule;
  std::optional<std::uint64_t> query;
  double score = 0;
  bool offer(std::uint64_t number, std::optional<double> s) {
    if (s && (!query || *s > score)) {
      query = number;
      score = *s;
      return rule == PickRule::kFirstRefined;
    }
    return false;
  }
};

}  // namespace

std::optional<double> pickScore(PickRule rule, const trace::QueryEvent& q) {
  if (q.steps.size() < 2) return std::nullopt;
  return score(rule, q.steps.size(), q.steps.front().phi - q.steps[q.chosen_step].phi);
}

std::optional<double> pickScore(PickRule rule, const trace::TraceIndex::QueryEntry& q) {
  return score(rule, q.steps, q.phi_drop);
}

std::optional<std::uint64_t> pickQuery(const trace::IndexedTrace& trace, PickRule rule) {
  Best best{rule, std::nullopt, 0};
  for (const auto& q : trace.index().queryEntries()) {  // in file order, as a scan meets them
    if (best.offer(q.query, pickScore(rule, q))) break;
  }
  return best.query;
}

std::optional<std::uint64_t> pickQueryByScan(trace::IndexedTrace& trace, PickRule rule) {
  if (trace.index().queries() == 0) return std::nullopt;
  trace.seekSeq(0);
  trace::TraceReader& reader = trace.reader();
  trace::RecordKey key;
  trace::Record record;
  Best best{rule, std::nullopt, 0};
  while (reader.advance(key)) {
    if (key.type != trace::EventType::kQuery) continue;
    reader.decode(record);
    if (best.offer(key.query, pickScore(rule, std::get<trace::QueryEvent>(record.event)))) break;
  }
  return best.query;
}

}  // namespace fdit::viz
