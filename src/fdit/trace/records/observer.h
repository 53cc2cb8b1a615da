#pragma once

#include "fdit/trace/records/events.h"

namespace fdit::trace {

// The planner's instrumentation seam. A planner with no observer only tests a pointer; with
// one it fills the event records and calls these in planner order. Implementations must not
// keep references to the records (the planner reuses them).
class PlannerObserver {
 public:
  virtual ~PlannerObserver() = default;
  // False skips building the per-charge lists (the "summary" detail level).
  virtual bool wantsCharges() const { return true; }
  virtual void onBatch(const trace::BatchEvent& e) = 0;
  virtual void onQuery(const trace::QueryEvent& e) = 0;
  virtual void onTree(const trace::TreeEvent& e) = 0;
  virtual void onSolution(const trace::SolutionEvent& e) = 0;
  virtual void onEnd(const trace::EndEvent& e) = 0;
};

}  // namespace fdit::trace
