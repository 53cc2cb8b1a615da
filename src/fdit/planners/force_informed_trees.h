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
//
// Its parameters (parameter_table.h) are set three ways, all checked alike: by name and text
// through OMPL's ParamSet (`params().setParam("phi_max", "0.2")`, typed: bool, int, double, or
// an enum's word) or setParameter, and typed, through settings() and setSettings().
class ForceInformedTrees : public ompl::base::Planner {
 public:
  // FDIT* (NeighbourSearch::kElliptical, named "FDITstar" unless `name` says otherwise) or
  // EIT* (kKnn, "EITstar"), with the paper's settings.
  ForceInformedTrees(const ompl::base::SpaceInformationPtr& si, NeighbourSearch search,
                     const std::string& name = "");
  ~ForceInformedTrees() override;

  void setup() override;
  void clear() override;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  using ompl::base::Planner::solve;  // solve(seconds) and the other overloads stay callable
  void getPlannerData(ompl::base::PlannerData& data) const override;

  // The instrumentation seam; null (the default) costs a pointer test per event.
  void setObserver(trace::PlannerObserver* observer);

  // Every setting, typed. setSettings checks each against its row's range first and throws
  // std::invalid_argument naming the first one outside it, changing nothing; it sets what it
  // is given (`variant` is only recorded: planners::setVariant sets the rows it stands for).
  // Call before solve().
  const Settings& settings() const { return settings_; }
  void setSettings(const Settings& settings);
  // Sets a parameter from its text as ParamSet does, but a value it refuses throws
  // std::invalid_argument with a message naming the parameter, the text and what it allows
  // (ParamSet only returns false).
  void setParameter(const std::string& name, const std::string& text);
  // The rows, with each one's type, range, default and description (`fdit plan --list-params`).
  const std::vector<ParameterRow>& parameterRows() const { return rows_; }

  double bestCost() const;
  std::uint64_t queryCount() const;
  std::uint32_t batchCount() const;

 private:
  void declareParameters();

  Settings settings_;
  std::vector<ParameterRow> rows_;  // bound to settings_
  trace::PlannerObserver* observer_ = nullptr;
  std::unique_ptr<planners::OmplSearchContext> context_;
  std::unique_ptr<planners::InformedSearch> search_;
};

}  // namespace fdit::planners
