#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.h"
#include "fdit/cli/number_checks.h"
#include "fdit/common/limits.h"
#include "fdit/common/output_file.h"
#include "fdit/common/signal_note.h"
#include "fdit/common/usage_error.h"
#include "fdit/common/value_text.h"
#include "fdit/nn/metric.h"
#include "fdit/plan_protocol/plan_request.h"
#include "fdit/plan_protocol/plan_result.h"
#include "fdit/planners/registry.h"
#include "fdit/robot/robot_task.h"
#include "fdit/run/plan_run.h"
#include "fdit/scene/scene_file.h"
#include "fdit/trace/header.h"
#include "fdit/trace/trace_writer.h"
#include "programs.h"

namespace fdit::cli {
namespace {

static_assert(scene::kMaxDimension <= nn::kMaxDimension,
              "a scene the loader accepts must fit the planners' nearest-neighbour index");

// What to run (the protocol's request, which parents build their argv from) and what else to
// do with it.
struct PlanOptions {
  plan_protocol::PlanRequest run;
  std::vector<std::string> sets;  // --set name=value, as typed
  bool list_params = false;
  bool verbose = false;
};

std::pair<std::string, std::string> splitSetting(const std::string& s) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw UsageError("--set expects name=value, got '" + s + "'");
  }
  return {s.substr(0, eq), s.substr(eq + 1)};
}

void printHuman(const scene::Scene& scene, const run::RunResult& r, double time_limit) {
  auto opt = [](const std::optional<double>& v, const char* unit) {
    if (!v) return std::string("-");
    std::ostringstream s;
    s << std::setprecision(6) << *v << unit;
    return s.str();
  };
  // A robot world's bodies are the task's, not box obstacles of R^n (as `fdit scene check`).
  const std::size_t boxes = scene.robot ? scene.robot->world.size() : scene.obstacles.size();
  std::cout << "scene           " << (scene.name.empty() ? scene.source_path : scene.name) << " ("
            << scene.dimension << "-D, " << (scene.robot ? "robot, " : "") << boxes
            << (scene.robot ? " world boxes" : " boxes");
  if (scene.instance) std::cout << ", instance " << scene.instance;
  std::cout << ")\n"
            << "planner         " << r.planner << "   seed " << r.seed << "   time limit "
            << time_limit << " s\n"
            << "solved          " << (r.solved ? "yes" : "no") << "\n"
            << "t_init          " << opt(r.t_init, " s") << "\n"
            << "c_init          " << opt(r.c_init, "") << "\n"
            << "c_final         " << opt(r.c_final, "") << "\n"
            << "states          " << r.states << "\n"
            << "collision checks " << r.state_checks << " states in " << r.motion_checks
            << " motion checks\n";
  if (r.solved) std::cout << "path            " << r.path.size() << " waypoints\n";
}

void writePath(OutputFile& out, const run::RunResult& r) {
  out.stream() << std::setprecision(17);
  for (const auto& q : r.path) {
    for (std::size_t i = 0; i < q.size(); ++i) out.stream() << (i ? " " : "") << q[i];
    out.stream() << "\n";
  }
  out.commit();
}

// No output may replace a file the run reads, nor two outputs share a name.
void refuseOverwrites(const PlanOptions& o, const scene::Scene& scene) {
  std::vector<NamedFile> inputs;
  for (std::size_t i = 0; i < scene.files.size(); ++i) {
    inputs.push_back({i == 0 ? "the --scene file" : "the URDF the scene reads", scene.files[i]});
  }
  refuseOutputsOverInputs({{"--trace", o.run.trace}, {"--path", o.run.path}}, inputs);
}

// A trace is worth writing only if it reads back: a batch record larger than the record
// limit (FDIT_MAX_RECORD_BYTES) makes every reader refuse the trace from that batch on.
void refuseUnreadableBatches(const trace::RunSettings& run, std::size_t dimension) {
  for (const auto& [name, value] : run.parameters) {
    if (name != "samples_per_batch") continue;
    const std::uint64_t samples = std::strtoull(value.c_str(), nullptr, 10);
    const std::uint64_t bytes = trace::batchRecordBytesAtLeast(samples, dimension);
    if (bytes > limitValue(Limit::kRecordBytes)) {
      throw UsageError("--trace: samples_per_batch=" + value + " in " + std::to_string(dimension) +
                       "-D makes batch records of at least " + formatBytes(bytes) + ", above " +
                       describeLimit(Limit::kRecordBytes) +
                       ", so no reader would read the trace past its first batch; raise the "
                       "limit (when reading it too) or draw fewer samples a batch");
    }
  }
}

// After the run: a record past the limit all the same (a JSON line is longer than the bound
// above) is said, with the limit that reads it.
void warnOfLargeRecords(const trace::TraceWriter& writer) {
  const trace::LargestRecord& r = writer.largestRecord();
  if (r.bytes <= limitValue(Limit::kRecordBytes)) return;
  std::cerr << "fdit: warning: record " << r.seq << " of " << writer.path() << " (a "
            << trace::typeName(r.type) << " record) is " << formatBytes(r.bytes) << ", above "
            << describeLimit(Limit::kRecordBytes) << "; reading the trace needs "
            << "FDIT_MAX_RECORD_BYTES=" << r.bytes << " or more\n";
}

// Checks everything about --trace first, so a mistake leaves no file behind, then creates the
// trace (its header written) and attaches it to the planner.
std::unique_ptr<trace::TraceWriter> openTrace(const PlanOptions& o, const scene::Scene& scene,
                                              ompl::base::Planner& planner, double time_limit) {
  trace::TraceWriterOptions options;
  options.detail = trace::parseDetail(o.run.trace_detail);
  trace::traceFormatForPath(o.run.trace);
  if (!planners::attachObserver(planner, nullptr)) {
    throw UsageError("planner " + o.run.planner + " does not record traces; use eit or fdit");
  }
  const trace::RunSettings run{o.run.planner, planners::plannerParameters(planner), o.run.seed,
                               time_limit, o.run.batches};
  refuseUnreadableBatches(run, scene.dimension);
  auto writer =
      std::make_unique<trace::TraceWriter>(o.run.trace, trace::makeHeader(scene, run), options);
  planners::attachObserver(planner, writer.get());
  return writer;
}

// The protocol's answer (plan_result.h): the result, whatever else the planner reports at the
// end (batches, queries, ..., by OMPL progress property name without its type) and every
// parameter's value in this run, the defaults and the --set ones alike.
plan_protocol::PlanResult resultOf(const scene::Scene& scene, const run::RunResult& r,
                                   double time_limit, const ompl::base::Planner& planner) {
  plan_protocol::PlanResult p;
  p.planner = r.planner;
  p.scene = scene.name;
  p.instance = scene.instance;
  p.seed = r.seed;
  p.time_limit = time_limit;
  p.solved = r.solved;
  p.t_init = r.t_init;
  p.c_init = r.c_init;
  p.c_final = r.c_final;
  p.solutions = r.solutions;
  p.wall_time = r.wall_time;
  p.states = r.states;
  p.state_checks = r.state_checks;
  p.motion_checks = r.motion_checks;
  for (const auto& [name, property] : planner.getPlannerProgressProperties()) {
    p.progress.emplace_back(name.substr(0, name.rfind(' ')),
                            plan_protocol::progressValue(property()));
  }
  p.parameters = planners::plannerParameters(planner);
  return p;
}

// One line a parameter: its name, type, OMPL range, default, its value here when --set changed
// it, and what it does.
void listParameters(const std::string& name, const ompl::base::Planner& planner,
                    const ompl::base::SpaceInformationPtr& si) {
  const auto params = planners::describeParameters(name, planner, si);
  std::vector<std::array<std::string, 4>> cells = {{"parameter", "type", "range", "default"}};
  for (const auto& p : params) {
    cells.push_back(
        {p.name, p.type, p.range,
         p.value == p.default_text ? p.default_text : p.default_text + " (here " + p.value + ")"});
  }
  std::array<std::size_t, 4> width{};
  for (const auto& row : cells) {
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::string line;
    for (std::size_t c = 0; c < cells[i].size(); ++c) {
      line += cells[i][c] + std::string(width[c] - cells[i][c].size() + 2, ' ');
    }
    line += i == 0 ? "description" : params[i - 1].description;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::cout << line << "\n";
  }
}

void runPlan(const PlanOptions& o) {
  ompl::msg::setLogLevel(o.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
  // Before any OMPL object exists: every RNG OMPL makes afterwards derives from this seed.
  ompl::RNG::setSeed(o.run.seed);
  auto scene =
      std::make_shared<const scene::Scene>(scene::loadSceneFile(o.run.scene, {o.run.instance}));
  run::OmplProblem problem = run::makeOmplProblem(scene);
  std::vector<std::pair<std::string, std::string>> settings;
  for (const auto& s : o.sets) settings.push_back(splitSetting(s));
  auto planner =
      planners::makeConfiguredPlanner(o.run.planner, problem.si, settings, o.run.batches);
  if (o.list_params) return listParameters(o.run.planner, *planner, problem.si);
  const double time_limit = o.run.time > 0 ? o.run.time : scene->time_limit;
  refuseOverwrites(o, *scene);
  // Both outputs exist as temporaries from here on and replace their targets only when the
  // run has finished well; whatever happens, a file already at either name stays as it was.
  std::unique_ptr<OutputFile> path_file;
  if (!o.run.path.empty()) path_file = std::make_unique<OutputFile>(o.run.path);
  std::unique_ptr<trace::TraceWriter> trace_writer;
  std::unique_ptr<SignalNote> note;
  if (!o.run.trace.empty()) {
    trace_writer = openTrace(o, *scene, *planner, time_limit);
    note = std::make_unique<SignalNote>("the trace so far is in " + trace_writer->partialPath() +
                                        " (it reads up to its last batch)");
  }
  run::RunResult r;
  try {
    r = run::runPlanner(problem, *planner, {time_limit});
  } catch (...) {
    if (trace_writer) {
      planners::attachObserver(*planner, nullptr);
      if (trace_writer->events() == 0) {
        trace_writer->discard();  // a run that never ran leaves no trace behind
      } else {
        std::cerr << "fdit: the trace so far is in " << trace_writer->keepPartial() << "\n";
      }
    }
    throw;
  }
  if (trace_writer) {
    planners::attachObserver(*planner, nullptr);
    trace_writer->close();
    note.reset();
    warnOfLargeRecords(*trace_writer);
  }
  r.planner = o.run.planner;
  if (path_file) {
    if (r.solved) {
      writePath(*path_file, r);
    } else {
      path_file.reset();  // no path: the temporary goes, a file already at that name stays
    }
  }
  if (o.run.json) {
    std::cout << plan_protocol::encodeResultLine(resultOf(*scene, r, time_limit, *planner)) << "\n";
  } else {
    printHuman(*scene, r, time_limit);
  }
  if (!o.run.path.empty() && !r.solved) {
    // The run itself went fine and its result is above; only the path asked for is missing.
    std::cout.flush();
    std::cerr << "fdit: no solution, so no path was written to " << o.run.path << "\n";
    throw CLI::RuntimeError(1);
  }
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = addCommand(app, "plan");
  cmd->add_option("--scene", o->run.scene, "Scene file (scenes/*.yaml)")->required();
  cmd->add_option("--instance", o->run.instance,
                  "Generator instance, 1..N (random_rectangles scenes)")
      ->check(wholeNumber(1, std::numeric_limits<int>::max()));
  std::string names;
  for (const auto& p : planners::plannerCatalogue()) names += "\n  " + p.name + ": " + p.summary;
  cmd->add_option("--planner", o->run.planner, "Planner, one of:" + names)->capture_default_str();
  cmd->add_option("--time", o->run.time, "Time limit in seconds (default: the scene's)")
      ->check(realNumber({0, kMaxSeconds, true, false}));
  cmd->add_option("--batches", o->run.batches,
                  "Stop after this many batches whatever the time (the reproducible mode; "
                  "--time still bounds the run)")
      ->check(wholeNumber(1, std::numeric_limits<std::uint32_t>::max()));
  cmd->add_option("--seed", o->run.seed,
                  "Random seed, 1 to 4294967295 (OMPL reads 0 as 'no seed'); same seed and "
                  "inputs, same run")
      ->check(wholeNumber(1, std::numeric_limits<std::uint32_t>::max()))
      ->capture_default_str();
  cmd->add_option("--set", o->sets, "Planner parameter name=value (repeatable; see --list-params)");
  cmd->add_option("--path", o->run.path,
                  "Write the solution path, one waypoint per line; a run without a solution "
                  "writes none and exits 1 after its result");
  cmd->add_flag("--json", o->run.json, "Print one JSON line instead of the table");
  cmd->add_flag("--list-params", o->list_params,
                "List the planner's parameters (type, range, default, description; the value "
                "here when --set changed it) and stop");
  cmd->add_flag("-v,--verbose", o->verbose, "Let OMPL log at info level");
  cmd->add_option("--trace", o->run.trace,
                  "Record every decision into a trace file (.jsonl, .jsonl.zst, .fdtrace, "
                  ".fdtrace.zst; eit and fdit only)");
  cmd->add_option("--trace-detail", o->run.trace_detail, "full, or summary (no per-charge records)")
      ->check(CLI::IsMember({"full", "summary"}))
      ->capture_default_str();
  cmd->callback([o] { runPlan(*o); });
}

}  // namespace fdit::cli
