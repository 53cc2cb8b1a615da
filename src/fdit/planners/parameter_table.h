#pragma once

#include <functional>
#include <string>
#include <vector>

#include "fdit/planners/informed/core_params.h"

namespace fdit::planners {

// One parameter of the EIT*/FDIT* planner as OMPL's ParamSet shows it: text in, text out.
// `set` reads the text once (fdit/common/value_text.h) and throws std::invalid_argument naming
// the parameter, the text and what it allows; the planner then holds typed values only.
struct ParameterRow {
  std::string name;
  std::string allowed;  // the range suggestion: "axis,oriented", "a number in (0, 1]", ...
  std::function<void(const std::string&)> set;
  std::function<std::string()> get;
};

// Every parameter, bound to the settings it changes. `variant` switches several of them at
// once (setVariant).
std::vector<ParameterRow> parameterTable(CoreParams& core, NeighbourParams& neighbours,
                                         Variant& variant);

// Sets the switches the two readings of FDIT* differ in: the paper's, or what the authors'
// public code does (docs/design.md, "The authors' code").
// Every row `reference` sets is set back to its default by `paper`; `neighbours` (the planner's
// identity, eit or fdit) is left alone. Applied when `variant` is set, so a later --set of one
// of these rows wins: `variant=reference,use_k_nearest=1` is the reference with k-nearest, the
// other order is the reference.
void setVariant(Variant variant, CoreParams& core, NeighbourParams& neighbours);

}  // namespace fdit::planners
