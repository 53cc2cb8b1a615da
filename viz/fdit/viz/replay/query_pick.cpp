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

std::optional<double> pickScore(PickRule rule, const trace::QueryEvent& q) {
  if (q.steps.size() < 2) return std::nullopt;  // every rule wants a refined query
  switch (rule) {
    case PickRule::kFirstRefined:
      return 0.0;  // all equal: the first wins
    case PickRule::kMostSteps:
      return static_cast<double>(q.steps.size());
    case PickRule::kMaxPhiDrop:
      return q.steps.front().phi - q.steps[q.chosen_step].phi;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> pickQuery(trace::IndexedTrace& trace, PickRule rule) {
  if (trace.index().queries() == 0) return std::nullopt;
  trace.seekSeq(0);
  trace::TraceReader& reader = trace.reader();
  trace::RecordKey key;
  trace::Record record;
  std::optional<std::uint64_t> best;
  double best_score = 0;
  while (reader.advance(key)) {
    if (key.type != trace::EventType::kQuery) continue;
    reader.decode(record);
    const auto score = pickScore(rule, std::get<trace::QueryEvent>(record.event));
    if (score && (!best || *score > best_score)) {
      best = key.query;
      best_score = *score;
      if (rule == PickRule::kFirstRefined) break;
    }
  }
  return best;
}

}  // namespace fdit::viz
