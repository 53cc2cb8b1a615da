#include "fdit/bench/bench_record.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "fdit/bench/cost_curves.h"
#include "fdit/common/infinity.h"
#include "fdit/common/input_error.h"
#include "fdit/common/json_fields.h"
#include "fdit/common/json_parse.h"
#include "fdit/common/limits.h"
#include "fdit/common/value_text.h"

namespace fdit::bench {
namespace {

using Json = nlohmann::json;
using Ordered = nlohmann::ordered_json;
using plan_protocol::PlanResult;

// A runs file's line: the campaign's fields, the run's result (plan_result.h), its cost over
// time and its provenance, in this order (bench/README.md, "Runs files").
const std::vector<std::string> kCampaignFields = {
    "campaign", "campaign_id", "index", "campaign_runs", "problem",  "label",
    "planner",  "overrides",   "run",   "seed",          "instance", "time_limit",
    "batches",  "status",      "exit",  "seconds",       "date"};
const std::vector<std::string> kTrailingFields = {"cost_over_time", "fdit_version", "fdit_commit",
                                                  "ompl_version",   "host",         "cpu"};
// The result fields a run without a result (any status but ok) writes, and its last lines.
const std::vector<std::string> kNoResultFields = {"scene",  "solved",  "t_init",
                                                  "c_init", "c_final", "solutions"};
constexpr const char* kError = "error";

std::vector<std::string> joined(std::initializer_list<const std::vector<std::string>*> lists) {
  std::vector<std::string> all;
  for (const auto* l : lists) all.insert(all.end(), l->begin(), l->end());
  return all;
}

std::vector<std::pair<std::string, std::string>> textPairs(const Json& object) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [k, v] : object.items()) {
    if (!v.is_string() && !v.is_number()) {
      throw std::invalid_argument("the value of '" + k + "' is not a number or text");
    }
    out.emplace_back(k, v.is_string() ? v.get<std::string>() : v.dump());
  }
  return out;
}

// The result's fields of a BenchRun.
void takeResult(const PlanResult& p, BenchRun& r) {
  r.solved = p.solved;
  r.t_init = p.t_init;
  r.c_init = p.c_init;
  r.c_final = p.c_final;
  r.solutions = p.solutions;
  r.wall_time = p.wall_time;
  r.states = p.states;
  r.state_checks = p.state_checks;
  r.motion_checks = p.motion_checks;
  r.parameters = p.parameters;
  for (const auto& [name, value] : p.progress) {
    if (const auto* whole = std::get_if<std::int64_t>(&value)) {
      r.progress.emplace_back(name, static_cast<double>(*whole));
    } else if (const auto* real = std::get_if<double>(&value)) {
      r.progress.emplace_back(name, *real);
    }
  }
}

// A line `fdit plan --json` printed, read alone (`fdit bench --from` takes those too): the
// scene names the problem and the planner the row.
BenchRun fromResultLine(const std::string& line) {
  const PlanResult p = plan_protocol::decodeResultLine(line);
  BenchRun r;
  r.problem = p.scene;
  r.planner = r.planner_name = p.planner;
  r.instance = p.instance;
  r.seed = p.seed;
  r.time_limit = p.time_limit;
  takeResult(p, r);
  return r;
}

BenchRun fromCampaignRow(const Json& j, const std::string& line) {
  const JsonFields f(j);
  BenchRun r;
  r.status = f.text("status");
  const bool ok = r.status == run_status::kOk;
  const auto& result = plan_protocol::resultFields();
  const std::vector<std::string> error_field = {kError};
  f.expectOnly(joined({&kCampaignFields, &result, &kTrailingFields, &error_field}));
  f.expectAll(joined({&kCampaignFields, ok ? &result : &kNoResultFields, &kTrailingFields}));
  if (ok && f.has(kError)) throw std::invalid_argument("a run with status ok has an 'error'");
  if (!ok) {
    for (const std::string& k : result) {
      if (f.has(k) &&
          std::find(kNoResultFields.begin(), kNoResultFields.end(), k) == kNoResultFields.end() &&
          std::find(kCampaignFields.begin(), kCampaignFields.end(), k) == kCampaignFields.end()) {
        throw std::invalid_argument("a run with status " + r.status + " has a result field '" + k +
                                    "'");
      }
    }
  }
  r.campaign = f.text("campaign");
  r.campaign_id = f.text("campaign_id");
  r.index = f.whole<std::size_t>("index");
  r.campaign_runs = f.whole<std::size_t>("campaign_runs");
  r.problem = f.text("problem");
  r.planner = f.text("label");
  r.planner_name = f.text("planner");
  r.overrides = textPairs(f.object("overrides"));
  r.run = f.whole<int>("run");
  r.seed = f.whole<unsigned>("seed");
  r.instance = f.whole<int>("instance");
  r.time_limit = f.real("time_limit");
  r.batches = f.whole<unsigned>("batches");
  r.exit = f.text("exit");
  r.seconds = f.real("seconds");
  r.date = f.text("date");
  if (ok) {
    // The result as `fdit plan --json` printed it: its own fields, and the four the campaign's
    // fields hold for it.
    Json printed = Json::object();
    for (const std::string& k : result) printed[k] = j.at(k);
    takeResult(plan_protocol::decodeResultLine(printed.dump()), r);
  } else {
    f.text("scene");
    r.solved = f.flag("solved");
    r.t_init = f.optionalReal("t_init");
    r.c_init = f.optionalReal("c_init");
    r.c_final = f.optionalReal("c_final");
    if (!f.array("solutions").empty()) {
      throw std::invalid_argument("a run with status " + r.status + " has solutions");
    }
    if (f.has(kError)) f.text(kError);
  }
  const Json& costs = f.object("cost_over_time");
  const JsonFields c(costs);
  c.expectOnly({"interval", "costs"});
  r.cost_interval = c.real("interval");
  for (const Json& v : c.array("costs")) {
    if (!v.is_null() && !v.is_number()) {
      throw std::invalid_argument(
          "field 'cost_over_time.costs' holds an item that is not a "
          "number or null");
    }
    r.costs.push_back(v.is_null() ? kInfinity : v.get<double>());
  }
  r.provenance = {f.text("fdit_version"), f.text("fdit_commit"), f.text("ompl_version"),
                  f.text("host"), f.text("cpu")};
  r.line = line;
  return r;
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
                        const Provenance& provenance, const PlanResult* result) {
  if ((outcome.status == run_status::kOk) != (result != nullptr)) {
    throw std::logic_error("a run has a result exactly when its status is ok");
  }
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
  std::vector<std::pair<double, double>> solutions;
  if (result) {
    // The campaign's planner, seed, instance and time limit stand for the result's.
    const Ordered printed = parseOrderedJsonText(plan_protocol::encodeResultLine(*result));
    for (const auto& [k, v] : printed.items()) {
      if (!j.contains(k)) j[k] = v;
    }
    solutions = result->solutions;
  } else {
    j["scene"] = problem.name;
    j["solved"] = false;
    for (const char* k : {"t_init", "c_init", "c_final"}) j[k] = nullptr;
    j["solutions"] = Ordered::array();
    if (!outcome.error.empty()) j[kError] = outcome.error;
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
  if (!j.contains("campaign")) return fromResultLine(line);
  return fromCampaignRow(j, line);
}

std::vector<BenchRun> readBenchRuns(const std::string& path) {
  std::istringstream in(readBoundedFile(path, "the benchmark runs file", Limit::kRunsBytes));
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
