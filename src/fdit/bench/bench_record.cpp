#include "fdit/bench/bench_record.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "fdit/bench/cost_curves.h"
#include "fdit/common/infinity.h"
#include "fdit/common/input_error.h"
#include "fdit/common/input_file.h"
#include "fdit/common/json_parse.h"
#include "fdit/common/value_text.h"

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

std::vector<std::pair<std::string, std::string>> textPairs(const Json& j, const char* name) {
  std::vector<std::pair<std::string, std::string>> out;
  const auto it = j.find(name);
  if (it == j.end() || it->is_null()) return out;
  if (!it->is_object())
    throw std::invalid_argument(std::string("field '") + name + "' is not an object");
  for (const auto& [k, v] : it->items()) {
    out.emplace_back(k, v.is_string() ? v.get<std::string>() : v.dump());
  }
  return out;
}

std::string text(const Json& j, const char* name) {
  const auto it = j.find(name);
  return it == j.end() || it->is_null() ? std::string() : it->get<std::string>();
}

// What a campaign adds to `fdit plan --json`'s line; every field may be absent (older files, or
// lines written by hand).
void readCampaignFields(const Json& j, BenchRun& r) {
  r.status = j.value("status", std::string(run_status::kOk));
  r.exit = text(j, "exit");
  r.planner_name = j.contains("planner") ? j["planner"].get<std::string>() : r.planner;
  r.campaign = text(j, "campaign");
  r.campaign_id = text(j, "campaign_id");
  if (j.contains("index")) r.index = j["index"].get<std::size_t>();
  r.campaign_runs = j.value("campaign_runs", std::size_t{0});
  r.run = j.value("run", 0);
  r.batches = j.value("batches", 0u);
  r.seconds = j.value("seconds", 0.0);
  r.wall_time = j.value("wall_time", 0.0);
  r.states = j.value("states", std::uint64_t{0});
  r.state_checks = j.value("state_checks", std::uint64_t{0});
  r.motion_checks = j.value("motion_checks", std::uint64_t{0});
  r.overrides = textPairs(j, "overrides");
  r.parameters = textPairs(j, "parameters");
  if (const auto p = j.find("progress"); p != j.end() && p->is_object()) {
    for (const auto& [k, v] : p->items()) {
      if (v.is_number()) r.progress.emplace_back(k, v.get<double>());
    }
  }
  if (const auto c = j.find("cost_over_time"); c != j.end() && c->is_object()) {
    r.cost_interval = member(*c, "interval").get<double>();
    for (const Json& v : member(*c, "costs")) {
      r.costs.push_back(v.is_null() ? kInfinity : v.get<double>());
    }
  }
  r.provenance = {text(j, "fdit_version"), text(j, "fdit_commit"), text(j, "ompl_version"),
                  text(j, "host"), text(j, "cpu")};
  r.date = text(j, "date");
}

}  // namespace

std::vector<double> sampleCosts(const std::vector<std::pair<double, double>>& solutions,
                                double interval, double until) {
  std::vector<double> out;
  if (!(interval > 0)) return out;
  // k interval for k = 1, 2, …, up to `until` give or take rounding.
  const auto n = static_cast<std::size_t>(std::floor(until / interval + 1e-9));
  out.reserve(n);
  for (std::size_t k = 1; k <= n; ++k)
    out.push_back(costAt(solutions, static_cast<double>(k) * interval));
  return out;
}

std::string campaignRow(const Campaign& campaign, const PlannedRun& run, const RunOutcome& outcome,
                        const Provenance& provenance, const std::string& plan_json) {
  using Ordered = nlohmann::ordered_json;
  const Ordered plan = plan_json.empty() ? Ordered::object() : parseOrderedJsonText(plan_json);
  if (!plan.is_object()) throw std::invalid_argument("a run's result is not a JSON object");
  const Problem& problem = campaign.problems.at(run.problem);
  const PlannerSpec& spec = campaign.planners.at(run.planner).spec;
  // Which run of what it is first, then what `fdit plan --json` said, then where it was made.
  Ordered j = Ordered::object();
  j["campaign"] = campaign.name;
  j["campaign_id"] = campaign.id();
  j["index"] = run.index;
  j["campaign_runs"] = run.of;
  j["problem"] = problem.name;
  j["label"] = spec.label;
  j["planner"] = spec.planner;
  Ordered overrides = Ordered::object();
  for (const auto& [k, v] : spec.parameters)
    overrides[k] = isJsonNumber(v) ? parseOrderedJsonText(v) : Ordered(v);
  j["overrides"] = overrides;
  j["run"] = run.run;
  j["seed"] = run.seed;
  j["instance"] = run.instance;
  j["time_limit"] = problem.time_limit;
  j["batches"] = campaign.batches;
  j["status"] = outcome.status;
  j["exit"] = outcome.exit;
  j["seconds"] = outcome.seconds;
  j["date"] = outcome.date;
  if (outcome.status == run_status::kOk) {
    for (const auto& [k, v] : plan.items()) {
      if (!j.contains(k)) j[k] = v;
    }
  } else {
    j["scene"] = problem.name;
    j["solved"] = false;
    for (const char* k : {"t_init", "c_init", "c_final"}) j[k] = nullptr;
    j["solutions"] = Ordered::array();
    if (!outcome.error.empty()) j["error"] = outcome.error;
  }
  std::vector<std::pair<double, double>> solutions;
  for (const auto& s : j["solutions"]) {
    solutions.emplace_back(s.at(0).get<double>(), s.at(1).get<double>());
  }
  Ordered costs = Ordered::array();
  for (double c : sampleCosts(solutions, campaign.progress_interval, problem.time_limit)) {
    costs.push_back(std::isfinite(c) ? Ordered(c) : Ordered(nullptr));
  }
  j["cost_over_time"] = {{"interval", campaign.progress_interval}, {"costs", costs}};
  j["fdit_version"] = provenance.fdit_version;
  j["fdit_commit"] = provenance.fdit_commit;
  j["ompl_version"] = provenance.ompl_version;
  j["host"] = provenance.host;
  j["cpu"] = provenance.cpu;
  return j.dump();
}

BenchRun benchRunFromJson(const std::string& line) {
  Json j;
  try {
    j = parseJsonText(line);
  } catch (const JsonTextError& e) {
    throw std::invalid_argument(e.what());
  }
  if (!j.is_object()) throw std::invalid_argument("not a JSON object");
  try {
    BenchRun r;
    r.problem = j.contains("problem") ? j["problem"].get<std::string>()
                                      : member(j, "scene").get<std::string>();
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
    readCampaignFields(j, r);
    r.line = line;
    return r;
  } catch (const Json::exception& e) {
    throw std::invalid_argument(std::string("a field of the wrong type: ") + e.what());
  }
}

std::vector<BenchRun> readBenchRuns(const std::string& path) {
  std::istringstream in(readInputFile(path, "the benchmark runs file"));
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
