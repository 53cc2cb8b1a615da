#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ompl::base {
class Planner;
class SpaceInformation;
}  // namespace ompl::base

namespace fdit::trace {
class PlannerObserver;
}  // namespace fdit::trace

namespace fdit::planners {

struct PlannerInfo {
  std::string name;     // what `fdit plan --planner` takes
  std::string summary;  // one line for `fdit plan --help` and error messages
};

// Every planner this build offers, in the order `fdit` lists them.
std::vector<PlannerInfo> plannerCatalogue();

// A planner by name, with the paper's settings as defaults (200 samples a batch, rewire factor
// 1.001, k-nearest, graph pruning, 5 % goal bias, exact solutions only). Unknown names throw
// UsageError listing the known ones.
std::shared_ptr<ompl::base::Planner> makePlanner(
    const std::string& name, const std::shared_ptr<ompl::base::SpaceInformation>& si);

// Sets one OMPL ParamSet parameter; an unknown name or a value OMPL refuses throws UsageError
// that lists the planner's parameters.
void setPlannerParameter(ompl::base::Planner& planner, const std::string& name,
                         const std::string& value);

// makePlanner, then each setting in order (setPlannerParameter), then, when `batches` > 0, the
// batch limit max_batches (UsageError for a planner without one). `fdit plan` builds its planner
// so, and `fdit bench` builds every spec once so before its first run.
std::shared_ptr<ompl::base::Planner> makeConfiguredPlanner(
    const std::string& name, const std::shared_ptr<ompl::base::SpaceInformation>& si,
    const std::vector<std::pair<std::string, std::string>>& settings, unsigned batches = 0);

// Attaches the instrumentation observer to a planner that records traces (eit, fdit) and
// returns true; returns false for planners that cannot (the OMPL baselines).
bool attachObserver(ompl::base::Planner& planner, trace::PlannerObserver* observer);

// Every parameter of the planner with its current value, sorted by name.
std::vector<std::pair<std::string, std::string>> plannerParameters(
    const ompl::base::Planner& planner);

// A parameter as `fdit plan --list-params` shows it.
struct ParameterInfo {
  std::string name;
  std::string type;          // bool, int, double, enum (text: a type OMPL does not name)
  std::string range;         // OMPL's range suggestion
  std::string default_text;  // its value in a planner just made
  std::string value;         // its value in `planner`
  std::string description;   // one line; empty for the OMPL baselines' parameters
};

// Every parameter of `planner` (made by makePlanner(name, si), then perhaps set): ours in the
// order of their rows, an OMPL baseline's by name.
std::vector<ParameterInfo> describeParameters(
    const std::string& name, const ompl::base::Planner& planner,
    const std::shared_ptr<ompl::base::SpaceInformation>& si);

}  // namespace fdit::planners
