#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "fdit/bench/bench_record.h"
#include "fdit/bench/benchmark.h"
#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"
#include "fdit/planners/registry.h"
#include "fdit/process/child_process.h"
#include "fdit/process/self_executable.h"
#include "fdit/process/shell_quote.h"
#include "fdit/run/ompl_problem.h"
#include "fdit/scene/scene_file.h"
#include "fdit/viz/plots/bench_figure.h"

namespace fdit::cli {
namespace {

struct BenchOptions {
  std::vector<std::string> scenes;
  std::vector<std::string> planners{"eit", "fdit"};
  int runs = 20;
  int jobs = 2;
  double time_scale = 1.0;
  std::string out;
  std::string table;
  std::string from;   // read the runs from this --out file instead of running them
  std::string plots;  // folder for one Fig. 6 plot per problem
};

struct Job {
  std::string problem;
  bench::PlannerSpec planner;
  std::string scene_file;
  int instance;
  unsigned seed;
  double time;
};

// Each run is its own `fdit plan` process: OMPL seeds its generators once per process, so
// that is what makes a run's seed mean the same thing as on the command line.
process::Command planCommand(const std::string& exe, const Job& j) {
  process::Command c;
  c.argv = {exe, "plan", "--json", "--scene", j.scene_file, "--planner", j.planner.planner};
  c.argv.insert(c.argv.end(), {"--seed", std::to_string(j.seed), "--time", std::to_string(j.time)});
  if (j.instance) c.argv.insert(c.argv.end(), {"--instance", std::to_string(j.instance)});
  for (const auto& [k, v] : j.planner.parameters) {
    c.argv.insert(c.argv.end(), {"--set", k + "=" + v});
  }
  // The planner stops itself at --time, but only between batches, and before it come loading
  // the scene and its robot and after it the JSON, all on a machine busy with --jobs runs. 30 s
  // more is far beyond what any of that takes, so only a run that hangs is stopped by it.
  c.timeout = j.time + 30;
  return c;
}

// The run's JSON line, the last one it printed (OMPL may have warned before it). Throws,
// naming the command and how it ended, when the run failed or printed no result.
std::string resultLine(const process::Command& c, const process::Result& r) {
  const std::string cmd = process::shellLine(c.argv);
  if (!r.ok()) {
    throw std::runtime_error("run failed (" + r.describe() + "): " + cmd + "\n" + r.output);
  }
  std::string out = r.output;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  const auto start = out.rfind('\n') + 1;  // npos + 1 == 0: a single line
  if (out.compare(start, 1, "{") != 0) {
    throw std::runtime_error("no result from: " + cmd + "\n" + out);
  }
  return out.substr(start);
}

// One plot per problem (PNG and SVG), from the runs' solution histories.
void writePlots(const std::vector<bench::BenchRun>& runs, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> problems;
  for (const bench::BenchRun& r : runs) {
    if (std::find(problems.begin(), problems.end(), r.problem) == problems.end()) {
      problems.push_back(r.problem);
    }
  }
  for (const std::string& problem : problems) {
    double limit = 0;
    bool history = false, solved = false;
    for (const bench::BenchRun& r : runs) {
      if (r.problem != problem) continue;
      limit = std::max(limit, r.time_limit);
      history = history || !r.solutions.empty();
      solved = solved || r.solved;
    }
    if (solved && !history) {
      std::cerr << "fdit bench: " << problem
                << ": the runs hold no solution history (written by an older fdit), so no plot; "
                   "run them again\n";
      continue;
    }
    if (!(limit > 0)) {
      std::cerr << "fdit bench: " << problem << ": the runs record no time limit, so no plot\n";
      continue;
    }
    viz::BenchFigureOptions options;
    options.title = problem;
    const viz::BenchFigure figure(viz::benchSeries(runs, problem), limit, options);
    for (const char* ext : {".png", ".svg", ".pdf"}) {
      const std::string path = (std::filesystem::path(dir) / ("fig6-" + problem + ext)).string();
      viz::writeBenchFigure(figure, path);
      std::cout << path << "\n";
    }
  }
}

void report(const std::vector<bench::BenchRun>& runs, const BenchOptions& o) {
  const std::string table = bench::benchTable(bench::summarise(runs));
  std::cout << table;
  if (!o.table.empty()) {
    OutputFile t(o.table);
    t.stream() << table;
    t.commit();
  }
  if (!o.plots.empty()) writePlots(runs, o.plots);
}

void runBench(const BenchOptions& o) {
  if (!o.from.empty()) {
    if (!o.scenes.empty() || !o.out.empty()) {
      throw UsageError("--from reads runs already made; it takes no --scene, --paper or --out");
    }
    return report(bench::readBenchRuns(o.from), o);
  }
  if (o.scenes.empty()) {
    throw UsageError("fdit bench needs at least one --scene (or --paper), or --from FILE");
  }
  std::vector<bench::PlannerSpec> planners;
  for (const auto& p : o.planners) planners.push_back(bench::parsePlannerSpec(p));
  // Every spec is built once, on the first scene, so that an unknown planner or parameter is one
  // error before anything runs, not a failed run.
  {
    auto first = std::make_shared<const scene::Scene>(scene::loadSceneFile(o.scenes.front()));
    const run::OmplProblem problem = run::makeOmplProblem(first);
    for (const auto& p : planners) {
      try {
        planners::makeConfiguredPlanner(p.planner, problem.si, p.parameters);
      } catch (const UsageError& e) {
        throw UsageError("planner spec '" + p.label + "': " + e.what());
      }
    }
  }
  std::vector<Job> jobs;
  for (const auto& file : o.scenes) {
    const scene::Scene scene = scene::loadSceneFile(file);  // bad scenes fail here, before any run
    for (const auto& planner : planners) {
      for (int r = 0; r < o.runs; ++r) {
        const int instance = scene.instance_count ? r % scene.instance_count + 1 : 0;
        jobs.push_back({scene.name, planner, file, instance, static_cast<unsigned>(r + 1),
                        scene.time_limit * o.time_scale});
      }
    }
  }
  const std::string exe = process::selfExecutable();
  std::vector<process::Job> children;
  for (const Job& j : jobs) children.push_back({planCommand(exe, j), {}});
  std::vector<std::string> lines(jobs.size());
  std::map<std::pair<std::string, std::string>, int> left;
  for (const Job& j : jobs) ++left[{j.problem, j.planner.label}];
  // A failed run throws out of the pool, which ends the runs still going.
  process::runJobs(children, static_cast<unsigned>(std::max(1, o.jobs)),
                   [&](std::size_t i, const process::Result& r) {
                     lines[i] = resultLine(children[i].command, r);
                     if (--left[{jobs[i].problem, jobs[i].planner.label}] == 0) {
                       std::cerr << "fdit bench: " << jobs[i].problem << " / "
                                 << jobs[i].planner.label << ": " << o.runs << " runs done\n";
                     }
                   });

  std::vector<bench::BenchRun> runs;
  std::unique_ptr<OutputFile> out;
  if (!o.out.empty()) out = std::make_unique<OutputFile>(o.out);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    auto j = nlohmann::json::parse(lines[i]);
    j["label"] = jobs[i].planner.label;
    const std::string line = j.dump();
    if (out) out->stream() << line << "\n";
    runs.push_back(bench::benchRunFromJson(line));
  }
  if (out) out->commit();
  report(runs, o);
}

}  // namespace

void addBenchCommand(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Run planners many times on scenes and print the paper's Table I statistics");
  cmd->add_option("--scene", o->scenes, "Scene file (repeatable)");
  cmd->add_flag_callback(
      "--paper",
      [o] {
        for (const char* s : {"rr-r4", "rr-r8", "rr-r16", "dw-r4", "dw-r8", "dw-r16"}) {
          o->scenes.push_back(std::string("scenes/") + s + ".yaml");
        }
      },
      "The paper's six problems (scenes/{rr,dw}-r{4,8,16}.yaml; run from the repository)");
  cmd->add_option("--planner", o->planners,
                  "Planner spec label=planner:param=value,... (repeatable; default eit, fdit)");
  cmd->add_option("--runs", o->runs,
                  "Runs per scene and planner (seeds 1..N; RR cycles its "
                  "instances)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "Runs at once")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--time-scale", o->time_scale, "Multiply every scene's time limit")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", o->out, "Write every run as a JSON line here");
  cmd->add_option("--table", o->table, "Also write the Markdown table here");
  cmd->add_option("--from", o->from,
                  "Read the runs from an --out file instead of running them (table and plots "
                  "again, no planning)");
  cmd->add_option("--plots", o->plots,
                  "Write the paper's Fig. 6 per problem here: success and median cost over time "
                  "with 99 % intervals, initial solutions (fig6-PROBLEM.png, .svg and .pdf)");
  cmd->callback([o] { runBench(*o); });
}

}  // namespace fdit::cli
