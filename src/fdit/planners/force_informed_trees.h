#pragma once

#include <ompl/base/Planner.h>

#include <memory>
#include <string>
#include <vector>

#include "fdit/planners/informed/core_params.h"
#include "fdit/planners/parameter_table.h"

namespace fdit::trace {
class PlannerObserver;
}  // namespace fdit::trace

namespace fdit::planners {

class InformedSearch;
class OmplSearchContext;

// The project's EIT*-style planner, and FDIT* when its neighbour search is elliptical. One
// class, so that EIT* and FDIT* differ only in the parameters a trace records (registered as
// `eit` and `fdit`; every FDIT* mechanism can be switched on its own). Needs an R^n state
// space and the path-length objective.
class ForceInformedTrees : public ompl::base::Planner {
 public:
  ForceInformedTrees(const ompl::base::SpaceInformationPtr& si, bool elliptical,
                     const std::string& name);
  ~ForceInformedTrees() override;

  void setup() override;
  void clear() override;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  using ompl::base::Planner::solve;  // solve(seconds) and the other overloads stay callable
  void getPlannerData(ompl::base::PlannerData& data) const override;

  // The instrumentation seam; null (the default) costs a pointer test per event.
  void setObserver(trace::PlannerObserver* observer);

  const planners::CoreParams& coreParams() const { return core_; }
  const planners::NeighbourParams& neighbourParams() const { return nbr_; }
  // Sets a parameter from its text as ParamSet does, but a value it refuses throws
  // std::invalid_argument with a message naming the parameter, the text and what it allows
  // (ParamSet only returns false).
  void setParameter(const std::string& name, const std::string& text);

  double bestCost() const;
  std::uint64_t queryCount() const;
  std::uint32_t batchCount() const;

 private:
  void declareParameters();

  planners::CoreParams core_;
  planners::NeighbourParams nbr_;
  Variant variant_ = Variant::kPaper;
  std::vector<ParameterRow> rows_;
  trace::PlannerObserver* observer_ = nullptr;
  std::unique_ptr<planners::OmplSearchContext> context_;
  std::unique_ptr<planners::InformedSearch> search_;
};

}  // namespace fdit::planners
