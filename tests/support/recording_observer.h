#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "fdit/trace/records/observer.h"

namespace fdit {

// Keeps what a planner decided — neighbour sets, tree changes, solutions — as text lines
// without any wall-clock values, so two runs can be compared line by line.
class RecordingObserver final : public trace::PlannerObserver {
 public:
  void onBatch(const trace::BatchEvent& e) override {
    std::ostringstream s;
    s.precision(17);
    s << "batch " << e.batch << " k " << e.k << " pruned " << e.pruned.size() << " added";
    for (const auto& a : e.added) s << " " << a.id << (a.valid ? "v" : "i");
    lines.push_back(s.str());
  }
  void onQuery(const trace::QueryEvent& e) override {
    std::ostringstream s;
    s << "query " << e.vertex << " k " << e.k << " ->";
    for (auto n : e.neighbours) s << " " << n;
    lines.push_back(s.str());
    queries.push_back(e);
  }
  void onTree(const trace::TreeEvent& e) override {
    std::ostringstream s;
    s << "tree " << trace::kindName(e.kind) << " " << e.parent << " " << e.child;
    lines.push_back(s.str());
  }
  void onSolution(const trace::SolutionEvent& e) override {
    std::ostringstream s;
    s.precision(17);
    s << "solution " << e.cost << (e.first ? " first" : "");
    lines.push_back(s.str());
    solution_costs.push_back(e.cost);
  }
  void onEnd(const trace::EndEvent& e) override { lines.push_back("end " + e.reason); }

  std::string text() const {
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
  }

  std::vector<std::string> lines;
  std::vector<double> solution_costs;
  std::vector<trace::QueryEvent> queries;
};

}  // namespace fdit
