#include "fdit/plan_protocol/plan_result.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>

#include "fdit/common/json_fields.h"
#include "fdit/common/json_parse.h"
#include "fdit/common/value_text.h"

namespace fdit::plan_protocol {
namespace {

using Json = nlohmann::json;
using Ordered = nlohmann::ordered_json;

Ordered optionalNumber(const std::optional<double>& v) {
  return v ? Ordered(*v) : Ordered(nullptr);
}

Json scalarJson(const Scalar& v) {
  return std::visit([](const auto& x) { return Json(x); }, v);
}

// The line as a message ends with it: its first 300 characters.
std::string quoted(const std::string& line) {
  constexpr std::size_t kShown = 300;
  return line.size() <= kShown ? line : line.substr(0, kShown) + "...";
}

[[noreturn]] void fail(const std::string& what) {
  throw ResultLineError(what);
}

Scalar scalarOf(const std::string& field, const std::string& key, const Json& v) {
  if (v.is_null()) return nullptr;
  if (v.is_number_integer()) {
    if (v.is_number_unsigned() &&
        v.get<std::uint64_t>() >
            static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      fail("field '" + field + "." + key + "' is out of range");
    }
    return v.get<std::int64_t>();
  }
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) return v.get<std::string>();
  fail("field '" + field + "." + key + "' is not a number, text or null");
}

}  // namespace

const std::vector<std::string>& resultFields() {
  static const std::vector<std::string> fields = {
      "planner",      "scene",         "instance", "seed",      "time_limit", "solved",
      "t_init",       "c_init",        "c_final",  "solutions", "wall_time",  "states",
      "state_checks", "motion_checks", "progress", "parameters"};
  return fields;
}

Scalar progressValue(const std::string& text) {
  if (text.empty()) return text;
  char* end = nullptr;
  errno = 0;
  const long long whole = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() + text.size() && errno == 0) return static_cast<std::int64_t>(whole);
  const double real = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return text;
  if (!std::isfinite(real)) return nullptr;
  return real;
}

std::string encodeResultLine(const PlanResult& r) {
  Ordered solutions = Ordered::array();
  for (const auto& [t, c] : r.solutions) solutions.push_back({t, c});
  Json progress = Json::object();
  for (const auto& [name, value] : r.progress) progress[name] = scalarJson(value);
  Json parameters = Json::object();
  for (const auto& [name, value] : r.parameters) {
    parameters[name] = isJsonNumber(value) ? parseJsonText(value) : Json(value);
  }
  const Ordered j = {{"planner", r.planner},
                     {"scene", r.scene},
                     {"instance", r.instance},
                     {"seed", r.seed},
                     {"time_limit", r.time_limit},
                     {"solved", r.solved},
                     {"t_init", optionalNumber(r.t_init)},
                     {"c_init", optionalNumber(r.c_init)},
                     {"c_final", optionalNumber(r.c_final)},
                     {"solutions", solutions},
                     {"wall_time", r.wall_time},
                     {"states", r.states},
                     {"state_checks", r.state_checks},
                     {"motion_checks", r.motion_checks},
                     {"progress", progress},
                     {"parameters", parameters}};
  return j.dump();
}

PlanResult decodeResultLine(const std::string& line) {
  try {
    Json j;
    try {
      j = parseJsonText(line);
    } catch (const JsonTextError& e) {
      fail(e.what());
    }
    const JsonFields f(j);
    f.expectOnly(resultFields());
    f.expectAll(resultFields());
    PlanResult r;
    r.planner = f.text("planner");
    r.scene = f.text("scene");
    r.instance = f.whole<int>("instance");
    r.seed = f.whole<std::uint32_t>("seed");
    r.time_limit = f.real("time_limit");
    r.solved = f.flag("solved");
    r.t_init = f.optionalReal("t_init");
    r.c_init = f.optionalReal("c_init");
    r.c_final = f.optionalReal("c_final");
    for (const Json& s : f.array("solutions")) {
      if (!s.is_array() || s.size() != 2 || !s[0].is_number() || !s[1].is_number()) {
        fail("field 'solutions' holds an item that is not [seconds, cost]");
      }
      r.solutions.emplace_back(s[0].get<double>(), s[1].get<double>());
    }
    r.wall_time = f.real("wall_time");
    r.states = f.whole<std::uint64_t>("states");
    r.state_checks = f.whole<std::uint64_t>("state_checks");
    r.motion_checks = f.whole<std::uint64_t>("motion_checks");
    for (const auto& [key, value] : f.object("progress").items()) {
      r.progress.emplace_back(key, scalarOf("progress", key, value));
    }
    for (const auto& [key, value] : f.object("parameters").items()) {
      if (!value.is_string() && !value.is_number()) {
        fail("field 'parameters." + key + "' is not a number or text");
      }
      r.parameters.emplace_back(key, value.is_string() ? value.get<std::string>() : value.dump());
    }
    return r;
  } catch (const std::invalid_argument& e) {
    throw ResultLineError(std::string(e.what()) + ", in the result line " + quoted(line));
  }
}

}  // namespace fdit::plan_protocol
