#pragma once

// The EIT*/FDIT* planner's parameters as rows: one row a parameter, with its type, its range in
// OMPL's syntax, its default and a one-line description, bound to the typed field it sets. The
// planner declares its OMPL ParamSet from the rows, `fdit plan --list-params` prints them, and
// tests/planners checks the parameter tables of README.md and docs/design.md against them.

#include <functional>
#include <string>
#include <vector>

#include "fdit/planners/informed/core_params.h"

namespace fdit::planners {

// How OMPL names the types (its ParamSet: bool, int, double, and enums as text).
enum class ParameterType : std::uint8_t { kFlag, kWhole, kReal, kChoice };
const char* typeName(ParameterType type);  // "bool", "int", "double", "enum"

struct ParameterRow {
  std::string name;
  ParameterType type = ParameterType::kChoice;
  // OMPL's range suggestion: "0,1" for a flag, "lo:step:hi" for numbers, "a,b,c" for a choice.
  // Exactly what is accepted is `accepts` (a number's range may be open, or have an extra
  // value such as -1).
  std::string range;
  std::string accepts;       // "a number in (0, 1]", "one of axis, oriented, arm", ...
  std::string default_text;  // the value before anything is set, as text
  std::string description;   // one line
  // Text in, text out. `set` reads the text once (fdit/common/value_text.h) and throws
  // std::invalid_argument naming the parameter, the text and what it allows, changing nothing.
  std::function<void(const std::string&)> set;
  std::function<std::string()> get;
};

// Every parameter, bound to `settings` (which must outlive the rows); the defaults are the
// values `settings` holds now. `variant` switches several rows at once (setVariant).
std::vector<ParameterRow> parameterTable(Settings& settings);

// Throws std::invalid_argument naming the first field of `settings` outside its row's range
// (the same message as setting its text), e.g. "v_min: expected a number in (0, 1], got '0'".
void checkSettings(const Settings& settings);

// Sets the switches the two readings of FDIT* differ in: the paper's, or what the authors'
// public code does (docs/design.md, "The authors' code").
// Every row `reference` sets is set back to its default by `paper`; `neighbours` (the planner's
// identity, eit or fdit) is left alone. Applied when `variant` is set, so a later --set of one
// of these rows wins: `variant=reference,use_k_nearest=1` is the reference with k-nearest, the
// other order is the reference.
void setVariant(Variant variant, CoreParams& core, NeighbourParams& neighbours);

}  // namespace fdit::planners
