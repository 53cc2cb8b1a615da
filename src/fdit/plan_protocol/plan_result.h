#pragma once

// The line `fdit plan --json` answers with: one JSON object of a fixed set of fields
// (bench/README.md, "Runs files", documents them). Written by fdit plan, read by the campaign
// runner and the bench records. Reading is strict: a missing field, an unknown one or one of
// the wrong type is a ResultLineError that names it and quotes the line, never a default.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace fdit::plan_protocol {

// A scalar as the line holds it: null (a value JSON has no number for: inf, nan), a whole
// number, a real one, or text.
using Scalar = std::variant<std::nullptr_t, std::int64_t, double, std::string>;

struct PlanResult {
  std::string planner;  // the registry name it ran (fdit, eit, aitstar, ...)
  std::string scene;    // the scene's name
  int instance = 0;
  std::uint32_t seed = 0;
  double time_limit = 0;  // seconds
  bool solved = false;
  std::optional<double> t_init, c_init, c_final;     // null: no solution
  std::vector<std::pair<double, double>> solutions;  // every improvement: [seconds, cost]
  double wall_time = 0;                              // the solve call
  std::uint64_t states = 0, state_checks = 0, motion_checks = 0;
  // The planner's OMPL progress properties at the end, by name without their type.
  std::vector<std::pair<std::string, Scalar>> progress;
  // Every parameter's value in the run as ParamSet's text; written as a JSON number when the
  // text is one (isJsonNumber), else as the text.
  std::vector<std::pair<std::string, std::string>> parameters;
};

// The names of the line's fields, in the order they are written.
const std::vector<std::string>& resultFields();

// The line, without its newline. progress and parameters are written with their keys sorted.
std::string encodeResultLine(const PlanResult& result);

// A progress property's text (OMPL's) as the line writes it: a whole or real number as one,
// a non-finite number as null, anything else as the text.
Scalar progressValue(const std::string& text);

class ResultLineError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Reads a line `encodeResultLine` wrote. The message of a ResultLineError says what is wrong
// ("no field 'seed'", "unknown field 'sede'", "field 'solved' is not true or false") and ends
// with the line (its first 300 characters).
PlanResult decodeResultLine(const std::string& line);

}  // namespace fdit::plan_protocol
