#include "fdit/bench/bench_record.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fdit/common/input_error.h"

namespace fdit::bench {
namespace {

using Json = nlohmann::json;

const Json& member(const Json& j, const char* name) {
  const auto it = j.find(name);
  if (it == j.end()) throw std::invalid_argument(std::string("no field '") + name + "'");
  return *it;
}

std::optional<double> optionalNumber(const Json& j, const char* name) {
  const Json& v = member(j, name);
  if (v.is_null()) return std::nullopt;
  if (!v.is_number()) {
    throw std::invalid_argument(std::string("field '") + name + "' is not a number or null");
  }
  return v.get<double>();
}

}  // namespace

BenchRun benchRunFromJson(const std::string& line) {
  Json j;
  try {
    j = Json::parse(line);
  } catch (const Json::parse_error& e) {
    throw std::invalid_argument(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) throw std::invalid_argument("not a JSON object");
  try {
    BenchRun r;
    r.problem = member(j, "scene").get<std::string>();
    r.planner = j.contains("label") ? j["label"].get<std::string>()
                                    : member(j, "planner").get<std::string>();
    r.instance = j.value("instance", 0);
    r.seed = member(j, "seed").get<unsigned>();
    r.solved = member(j, "solved").get<bool>();
    r.t_init = optionalNumber(j, "t_init");
    r.c_init = optionalNumber(j, "c_init");
    r.c_final = optionalNumber(j, "c_final");
    r.time_limit = j.value("time_limit", 0.0);
    // Lines written before runs recorded their history have none; plots need it.
    if (j.contains("solutions")) {
      for (const Json& s : j["solutions"]) {
        if (!s.is_array() || s.size() != 2 || !s[0].is_number() || !s[1].is_number()) {
          throw std::invalid_argument("field 'solutions' holds an item that is not [time, cost]");
        }
        r.solutions.emplace_back(s[0].get<double>(), s[1].get<double>());
      }
    }
    return r;
  } catch (const Json::exception& e) {
    throw std::invalid_argument(std::string("a field of the wrong type: ") + e.what());
  }
}

std::vector<BenchRun> readBenchRuns(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, 0}, "cannot read the benchmark runs file");
  std::vector<BenchRun> runs;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      runs.push_back(benchRunFromJson(line));
    } catch (const std::invalid_argument& e) {
      throw InputError(
          {path, number, 0},
          std::string("expected one run as `fdit plan --json` prints it (") + e.what() + ")");
    }
  }
  if (runs.empty()) throw InputError({path, 0, 0}, "holds no runs");
  return runs;
}

}  // namespace fdit::bench
