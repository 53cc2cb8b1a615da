#include "fdit/planners/registry.h"

#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <map>

#include "fdit/common/usage_error.h"
#include "fdit/common/value_text.h"
#include "fdit/planners/baselines.h"
#include "fdit/planners/force_informed_trees.h"
#include "fdit/planners/parameter_table.h"

namespace fdit::planners {
namespace {

using Factory = std::function<std::shared_ptr<ompl::base::Planner>(
    const std::shared_ptr<ompl::base::SpaceInformation>&)>;

struct Entry {
  PlannerInfo info;
  Factory make;
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {{"fdit", "FDIT*: the EIT* core with force-directed elliptical neighbours (traced)"},
       [](const auto& si) {
         return std::make_shared<ForceInformedTrees>(si, NeighbourSearch::kElliptical);
       }},
      {{"eit", "EIT*: this project's EIT* core with plain k-nearest neighbours (traced)"},
       [](const auto& si) {
         return std::make_shared<ForceInformedTrees>(si, NeighbourSearch::kKnn);
       }},
      {{"rrtconnect", "OMPL RRT-Connect (bidirectional, not anytime)"}, makeRrtConnect},
      {{"informed-rrtstar", "OMPL Informed RRT* (5 % goal bias, k-nearest)"}, makeInformedRrtStar},
      {{"bitstar", "OMPL BIT* (200 samples a batch, k-nearest, pruning)"}, makeBitStar},
      {{"abitstar", "OMPL ABIT* (200 samples a batch, k-nearest, pruning)"}, makeAbitStar},
      {{"aitstar", "OMPL AIT* (200 samples a batch, k-nearest, pruning)"}, makeAitStar},
#ifdef FDIT_HAVE_OMPL_EIT
      {{"ompl-eit", "OMPL's own EIT* (200 samples a batch, k-nearest, pruning)"}, makeOmplEitStar},
#endif
  };
  return table;
}

std::string knownNames() {
  std::string s;
  for (const auto& e : entries()) s += (s.empty() ? "" : ", ") + e.info.name;
  return s;
}

// An OMPL parameter's range suggestion "lo:step:hi" as [lo, hi]; false if it is not one.
bool suggestedRange(const std::string& suggestion, double& lo, double& hi) {
  const auto first = suggestion.find(':'), last = suggestion.rfind(':');
  if (first == std::string::npos || first == last) return false;
  try {
    lo = std::stod(suggestion.substr(0, first));
    hi = std::stod(suggestion.substr(last + 1));
  } catch (const std::exception&) {
    return false;
  }
  return lo <= hi;
}

// An OMPL baseline's value read as strictly as ours (fdit/common/value_text.h), by the
// parameter's type and within the range OMPL declares for it, before OMPL's own lexical cast
// (which reads "nan", "2" as true and wraps "-5"). Returns the text to give OMPL.
std::string strictOmplValue(ompl::base::GenericParam& param, const std::string& name,
                            const std::string& value) {
  namespace ob = ompl::base;
  if (dynamic_cast<ob::SpecificParam<bool>*>(&param)) return readFlag(name, value) ? "1" : "0";
  double lo = 0, hi = 0;
  const bool ranged = suggestedRange(param.getRangeSuggestion(), lo, hi);
  const auto whole = [&](std::uint64_t max) {
    const auto min = ranged && lo > 0 ? static_cast<std::uint64_t>(lo) : 0;
    if (ranged && hi >= 0 && hi < static_cast<double>(max)) max = static_cast<std::uint64_t>(hi);
    return std::to_string(readCount(name, value, min, max));
  };
  if (dynamic_cast<ob::SpecificParam<unsigned int>*>(&param)) {
    return whole(std::numeric_limits<unsigned int>::max());
  }
  if (dynamic_cast<ob::SpecificParam<std::size_t>*>(&param)) {
    return whole(std::numeric_limits<std::uint32_t>::max());
  }
  if (dynamic_cast<ob::SpecificParam<double>*>(&param)) {
    return formatReal(readReal(name, value, ranged ? RealRange::between(lo, hi) : RealRange{}));
  }
  return value;  // a type our baselines do not have: OMPL's own reading
}

std::vector<std::string> parameterNames(const ompl::base::Planner& planner) {
  std::vector<std::string> names;
  planner.params().getParamNames(names);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

std::vector<PlannerInfo> plannerCatalogue() {
  std::vector<PlannerInfo> out;
  for (const auto& e : entries()) out.push_back(e.info);
  return out;
}

std::shared_ptr<ompl::base::Planner> makePlanner(
    const std::string& name, const std::shared_ptr<ompl::base::SpaceInformation>& si) {
  for (const auto& e : entries()) {
    if (e.info.name == name) return e.make(si);
  }
  throw UsageError("unknown planner '" + name + "'; expected one of: " + knownNames());
}

void setPlannerParameter(ompl::base::Planner& planner, const std::string& name,
                         const std::string& value) {
  const auto names = parameterNames(planner);
  if (!std::binary_search(names.begin(), names.end(), name)) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw UsageError("unknown parameter '" + name + "' for planner " + planner.getName() +
                     "; its parameters are: " + list);
  }
  if (auto* ours = dynamic_cast<ForceInformedTrees*>(&planner)) {
    try {
      ours->setParameter(name, value);
    } catch (const std::invalid_argument& e) {
      throw UsageError("planner " + planner.getName() + ": " + e.what());
    }
    return;
  }
  std::string text;
  try {
    text = strictOmplValue(planner.params()[name], name, value);
  } catch (const std::invalid_argument& e) {
    throw UsageError("planner " + planner.getName() + ": " + e.what());
  }
  // OMPL logs its own warning for a value it cannot parse; ours below says it better.
  const auto level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const bool accepted = planner.params().setParam(name, text);
  ompl::msg::setLogLevel(level);
  if (!accepted) {
    const std::string range = planner.params()[name].getRangeSuggestion();
    throw UsageError("planner " + planner.getName() + " refused " + name + "=" + value +
                     (range.empty() ? "" : " (expected one of " + range + ")") +
                     " (see `fdit plan --planner ... --list-params` for the current values)");
  }
}

std::shared_ptr<ompl::base::Planner> makeConfiguredPlanner(
    const std::string& name, const std::shared_ptr<ompl::base::SpaceInformation>& si,
    const std::vector<std::pair<std::string, std::string>>& settings, unsigned batches) {
  auto planner = makePlanner(name, si);
  for (const auto& [parameter, value] : settings) setPlannerParameter(*planner, parameter, value);
  if (batches > 0) {
    if (!planner->params().hasParam("max_batches")) {
      throw UsageError("planner " + name + " has no batch limit; --batches needs eit or fdit");
    }
    setPlannerParameter(*planner, "max_batches", std::to_string(batches));
  }
  return planner;
}

bool attachObserver(ompl::base::Planner& planner, trace::PlannerObserver* observer) {
  auto* traced = dynamic_cast<ForceInformedTrees*>(&planner);
  if (!traced) return false;
  traced->setObserver(observer);
  return true;
}

std::vector<std::pair<std::string, std::string>> plannerParameters(
    const ompl::base::Planner& planner) {
  std::map<std::string, std::string> values;
  planner.params().getParams(values);
  return {values.begin(), values.end()};
}

std::vector<ParameterInfo> describeParameters(
    const std::string& name, const ompl::base::Planner& planner,
    const std::shared_ptr<ompl::base::SpaceInformation>& si) {
  std::vector<ParameterInfo> out;
  if (const auto* ours = dynamic_cast<const ForceInformedTrees*>(&planner)) {
    for (const ParameterRow& row : ours->parameterRows()) {
      out.push_back(
          {row.name, typeName(row.type), row.range, row.default_text, row.get(), row.description});
    }
    return out;
  }
  namespace ob = ompl::base;
  const auto fresh = makePlanner(name, si);
  for (const std::string& n : parameterNames(planner)) {
    const ob::GenericParam& p = *planner.params().getParam(n);
    const char* type = dynamic_cast<const ob::SpecificParam<bool>*>(&p)          ? "bool"
                       : dynamic_cast<const ob::SpecificParam<double>*>(&p)      ? "double"
                       : dynamic_cast<const ob::SpecificParam<std::string>*>(&p) ? "text"
                                                                                 : "int";
    out.push_back({n, type, p.getRangeSuggestion(), fresh->params().getParam(n)->getValue(),
                   p.getValue(), ""});
  }
  return out;
}

}  // namespace fdit::planners
