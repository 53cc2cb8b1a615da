#include <ompl/config.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "commands.h"
#include "fdit/bench/bench_record.h"
#include "fdit/bench/benchmark.h"
#include "fdit/bench/campaign.h"
#include "fdit/bench/campaign_runner.h"
#include "fdit/bench/machine.h"
#include "fdit/bench/ompl_log.h"
#include "fdit/bench/runs_file.h"
#include "fdit/bench/table_report.h"
#include "fdit/cli/number_checks.h"
#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"
#include "fdit/planners/registry.h"
#include "fdit/run/ompl_problem.h"
#include "fdit/scene/scene_file.h"
#include "fdit/trace/header.h"
#include "programs.h"

namespace fdit::cli {
namespace {

struct BenchOptions {
  std::string campaign;  // a campaign file
  std::vector<std::string> scenes;
  std::vector<std::string> planners;
  int runs = 0;           // 0: the campaign's (20 for --scene)
  double time_scale = 0;  // 0: the campaign's (1 for --scene)
  unsigned batches = 0;
  int jobs = 2;
  std::string out;
  bool resume = false;
  std::string shard;
  std::string progress = "auto";
  std::string table;
  std::vector<std::string> from;       // read the runs from these files instead of running them
  std::string plots;                   // folder for one Fig. 6 plot per problem
  std::vector<std::string> plot_rows;  // labels the plots draw (none: every row)
  std::string logs;                    // folder for OMPL benchmark logs (besides the runs file's)
  std::string report;                  // Table I report (Markdown) with intervals and rank tests
  std::vector<std::string> baselines;  // the report's baselines, instead of the campaign's
};

struct MergeOptions {
  std::vector<std::string> files;
  std::string out, table, plots;
};

// Where the OMPL benchmark logs go, one per problem: beside a runs file (out/bench/quick.jsonl
// gives out/bench/quick.dw-r4.log, …), or in `dir`, named after the campaign.
std::string logPrefix(const std::string& runs_file, const std::string& dir,
                      const std::string& campaign) {
  namespace fs = std::filesystem;
  if (!dir.empty())
    return (fs::path(dir) / ((campaign.empty() ? "bench" : campaign) + ".")).string();
  const fs::path p(runs_file);
  return (p.parent_path() / (p.stem().string() + ".")).string();
}

void writeLogs(const std::vector<bench::BenchRun>& runs, const std::string& runs_file,
               const std::string& dir = "") {
  if (!dir.empty()) createOutputFolder(dir);
  const std::string prefix =
      logPrefix(runs_file, dir, runs.empty() ? std::string() : runs.front().campaign);
  for (const std::string& path : bench::writeOmplLogs(runs, prefix)) std::cout << path << "\n";
}

// The files one invocation writes, by the option that names them.
struct BenchOutputs {
  std::string runs_file;  // --out (appended run by run)
  bool logs_beside = false;
  std::string logs, table, report, plots;
};

// Every one of those files, named before any run starts, for the one output check: no output
// replaces an input (the campaign, a scene, a runs file read), none is a device or a FIFO, no
// two share a name.
void checkBenchOutputs(const BenchOutputs& o, const std::vector<std::string>& problems,
                       const std::string& campaign, const std::vector<NamedFile>& inputs) {
  std::vector<NamedFile> outputs{
      {"--out", o.runs_file}, {"--table", o.table}, {"--report", o.report}};
  for (const std::string& problem : problems) {
    if (o.logs_beside && !o.runs_file.empty()) {
      outputs.push_back(
          {"the OMPL log beside --out", logPrefix(o.runs_file, "", campaign) + problem + ".log"});
    }
    if (!o.logs.empty()) {
      outputs.push_back({"--logs", logPrefix("", o.logs, campaign) + problem + ".log"});
    }
    if (!o.plots.empty()) {
      for (const char* ext : kBenchPlotExtensions)
        outputs.push_back({"--plots", benchPlotPath(o.plots, problem, ext)});
    }
  }
  refuseOutputsOverInputs(outputs, inputs);
}

std::vector<NamedFile> runsFileInputs(const std::vector<std::string>& files, const char* role) {
  std::vector<NamedFile> inputs;
  for (const std::string& f : files) inputs.push_back({role, f});
  return inputs;
}

// What a campaign reads: its file (when it has one), every problem's scene (and URDF), the
// report's anchors.
std::vector<NamedFile> campaignInputs(const bench::Campaign& c, const std::string& file) {
  std::vector<NamedFile> inputs{{"the campaign file", file}};
  for (const bench::Problem& p : c.problems) {
    for (const std::string& f : p.files) inputs.push_back({"a scene file of the campaign", f});
  }
  for (const bench::AnchorSet& a : c.report.anchors) {
    inputs.push_back({"an anchor file of the report", a.file});
  }
  return inputs;
}

// The Table I report (--report): the campaign file's `report:` settings, unless --baseline
// names the baselines.
void writeReport(const std::vector<bench::BenchRun>& runs, const bench::ReportSettings& settings,
                 const BenchOptions& o) {
  bench::ReportOptions options;
  options.title = settings.title;
  options.baselines = o.baselines.empty() ? settings.baselines : o.baselines;
  OutputFile out(o.report);
  out.stream() << bench::reportMarkdown(runs, options);
  out.commit();
  std::cout << o.report << "\n";
}

// The table (stdout and --table), a line on runs that did not end well, and the plots.
void report(const std::vector<bench::BenchRun>& runs, const std::string& table_file,
            const std::string& plots, BenchPlotWriter write_plots,
            const std::vector<std::string>& plot_rows = {}) {
  const std::string table = bench::benchTable(bench::summarise(runs));
  std::cout << table;
  std::map<std::string, int> statuses;
  for (const bench::BenchRun& r : runs) {
    if (r.status != bench::run_status::kOk) ++statuses[r.status];
  }
  if (!statuses.empty()) {
    std::string line;
    for (const auto& [status, n] : statuses) {
      line += (line.empty() ? "" : ", ") + std::to_string(n) + " " + status;
    }
    std::cout << "\nRuns that did not end with a result (counted as unsolved): " << line << "\n";
  }
  if (!table_file.empty()) {
    OutputFile t(table_file);
    t.stream() << table;
    t.commit();
  }
  if (!plots.empty()) write_plots(runs, plots, plot_rows);
}

bench::Provenance provenance() {
  // Debian's OMPL 1.5.2 defines OMPL_VERSION as ""; its parts are right.
  const std::string ompl = std::to_string(OMPL_MAJOR_VERSION) + "." +
                           std::to_string(OMPL_MINOR_VERSION) + "." +
                           std::to_string(OMPL_PATCH_VERSION);
  return {FDIT_VERSION, trace::gitCommit(), ompl, bench::hostName(), bench::cpuModel()};
}

// Every spec is built once, on the first problem's scene, so that an unknown planner or
// parameter is one error before anything runs, not a failed run.
void checkPlanners(const bench::Campaign& c) {
  auto first =
      std::make_shared<const scene::Scene>(scene::loadSceneFile(c.problems.front().scene_file));
  const run::OmplProblem problem = run::makeOmplProblem(first);
  for (const bench::PlannerEntry& e : c.planners) {
    try {
      planners::makeConfiguredPlanner(e.spec.planner, problem.si, e.spec.parameters, c.batches);
    } catch (const UsageError& error) {
      throw UsageError("planner spec '" + e.spec.label + "': " + error.what());
    }
  }
}

bench::Campaign campaignOf(const BenchOptions& o) {
  if (!o.campaign.empty()) {
    if (!o.scenes.empty() || !o.planners.empty()) {
      throw UsageError(
          "a campaign file names its problems and planners; it takes no --scene, "
          "--paper or --planner");
    }
    return bench::loadCampaignFile(o.campaign, {o.runs, o.time_scale, o.batches});
  }
  if (o.scenes.empty()) {
    throw UsageError(
        "fdit bench needs a campaign file, at least one --scene (or --paper), or --from FILE");
  }
  std::vector<bench::PlannerSpec> specs;
  for (const auto& p : o.planners.empty() ? std::vector<std::string>{"eit", "fdit"} : o.planners) {
    specs.push_back(bench::parsePlannerSpec(p));
  }
  return bench::campaignOf(o.scenes, specs, o.runs > 0 ? o.runs : 20,
                           o.time_scale > 0 ? o.time_scale : 1.0, o.batches);
}

// --plots draws: in fdit (no `write_plots`), the whole command goes to fdit-draw at once.
void drawPlotsHere(const std::string& plots, BenchPlotWriter write_plots) {
  if (!plots.empty() && !write_plots) handOverToDrawing("bench --plots");
}

void runBench(const BenchOptions& o, BenchPlotWriter write_plots) {
  drawPlotsHere(o.plots, write_plots);
  if (!o.from.empty()) {
    if (!o.scenes.empty() || !o.out.empty() || o.resume) {
      throw UsageError(
          "--from reads runs already made; it takes no --scene, --paper, --out or --resume "
          "(a campaign file only for its report settings)");
    }
    const bench::MergedRuns merged = bench::mergeRunsFiles(o.from);
    std::vector<NamedFile> inputs = runsFileInputs(o.from, "a --from runs file");
    std::optional<bench::Campaign> c;
    if (!o.campaign.empty()) {
      c = campaignOf(o);
      const std::vector<NamedFile> read = campaignInputs(*c, o.campaign);
      inputs.insert(inputs.end(), read.begin(), read.end());
    }
    const std::string name = merged.runs.empty() ? "" : merged.runs.front().campaign;
    checkBenchOutputs({"", false, o.logs, o.table, o.report, o.plots}, problemsOf(merged.runs),
                      name, inputs);
    bench::ReportSettings settings;
    if (c) {
      // The campaign file gives the report its settings; it must be the runs' campaign.
      for (const bench::BenchRun& r : merged.runs) {
        if (r.campaign_id != c->id()) {
          throw UsageError("the runs in " + o.from.front() + " are of campaign " + r.campaign +
                           " (id " + r.campaign_id + "), not of " + o.campaign + " (id " + c->id() +
                           "): its scenes, limits, specs or counts differ");
        }
      }
      settings = c->report;
    }
    if (!o.logs.empty()) writeLogs(merged.runs, "", o.logs);
    if (!o.report.empty()) writeReport(merged.runs, settings, o);
    return report(merged.runs, o.table, o.plots, write_plots, o.plot_rows);
  }
  const bench::Campaign campaign = campaignOf(o);
  checkPlanners(campaign);

  bench::RunnerOptions runner;
  runner.fdit = planningProgram();
  runner.jobs = static_cast<unsigned>(std::max(1, o.jobs));
  runner.out = o.out;
  if (runner.out.empty() && !o.campaign.empty())
    runner.out = "out/bench/" + campaign.name + ".jsonl";
  if (o.resume && runner.out.empty()) throw UsageError("--resume needs the --out file to continue");
  runner.resume = o.resume;
  if (!o.shard.empty()) runner.shard = bench::parseShard(o.shard);
  std::vector<std::string> problems;
  for (const bench::Problem& p : campaign.problems) problems.push_back(p.name);
  checkBenchOutputs({runner.out, runner.shard.count == 1, o.logs, o.table, o.report, o.plots},
                    problems, campaign.name, campaignInputs(campaign, o.campaign));
  runner.provenance = provenance();
  runner.progress = o.progress == "bar"     ? bench::ProgressStyle::kBar
                    : o.progress == "lines" ? bench::ProgressStyle::kLines
                                            : bench::ProgressStyle::kAuto;
  bench::CampaignOutcome outcome;
  try {
    outcome = bench::runCampaign(campaign, runner);
  } catch (const bench::CampaignInterrupted& e) {
    std::cerr << "fdit bench: " << e.what() << "\n";
    throw CLI::RuntimeError(130);
  }
  // A shard's runs are a slice: its logs come from the merge.
  if (!runner.out.empty() && runner.shard.count == 1 && !outcome.runs.empty()) {
    writeLogs(outcome.runs, runner.out);
  }
  if (!o.logs.empty()) writeLogs(outcome.runs, "", o.logs);
  if (!o.report.empty()) writeReport(outcome.runs, campaign.report, o);
  report(outcome.runs, o.table, o.plots, write_plots, o.plot_rows);
}

void runMerge(const MergeOptions& o, BenchPlotWriter write_plots) {
  drawPlotsHere(o.plots, write_plots);
  const bench::MergedRuns merged = bench::mergeRunsFiles(o.files);
  checkBenchOutputs({o.out, true, "", o.table, "", o.plots}, problemsOf(merged.runs),
                    merged.runs.empty() ? "" : merged.runs.front().campaign,
                    runsFileInputs(o.files, "a runs file being merged"));
  if (!merged.missing.empty()) {
    std::cerr << "fdit bench merge: " << merged.missing.size() << " of " << merged.expected
              << " runs of the campaign are in none of the files (the first: run-list index "
              << merged.missing.front() << "); the table covers the others\n";
  }
  if (!o.out.empty()) {
    OutputFile out(o.out);
    for (const bench::BenchRun& r : merged.runs) out.stream() << r.line << "\n";
    out.commit();
    writeLogs(merged.runs, o.out);
  }
  report(merged.runs, o.table, o.plots, write_plots);
}

}  // namespace

std::vector<std::string> problemsOf(const std::vector<bench::BenchRun>& runs) {
  std::vector<std::string> problems;
  for (const bench::BenchRun& r : runs) {
    if (std::find(problems.begin(), problems.end(), r.problem) == problems.end()) {
      problems.push_back(r.problem);
    }
  }
  return problems;
}

std::string benchPlotPath(const std::string& dir, const std::string& problem, const char* ext) {
  return (std::filesystem::path(dir) / ("fig6-" + problem + ext)).string();
}

void addBenchCommand(CLI::App& app, BenchPlotWriter plots) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = addCommand(app, "bench");
  cmd->add_option("campaign", o->campaign,
                  "Campaign file: problems x planner specs x runs (bench/*.yaml, "
                  "bench/README.md)");
  cmd->add_option("--scene", o->scenes, "Scene file (repeatable), instead of a campaign file");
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
                  "Runs per problem and planner, seeds 1..N; RR cycles its instances (default "
                  "20; with a campaign file, replaces its counts)")
      ->check(wholeNumber(1, 1000000));
  cmd->add_option("--time-scale", o->time_scale,
                  "Multiply every problem's time limit (with a campaign file, replaces its)")
      ->check(realNumber({0, 1000, true, false}));
  cmd->add_option("--batches", o->batches,
                  "Stop every run after N batches: the repeatable mode (time still bounds it)")
      ->check(wholeNumber(1, 100000));
  cmd->add_option("-j,--jobs", o->jobs, "Runs at once")
      ->check(wholeNumber(1, 1024))
      ->capture_default_str();
  cmd->add_option("--out", o->out,
                  "Append every run as a JSON line here, flushed run by run (campaign files: "
                  "default out/bench/NAME.jsonl)");
  cmd->add_flag("--resume", o->resume,
                "Continue the campaign in --out: skip the runs it holds, make the others");
  cmd->add_option("--shard", o->shard,
                  "Make only slice i of N of the campaign's runs (i/N; merge the shards with "
                  "`fdit bench merge`)");
  cmd->add_option("--progress", o->progress, "bar, lines, or auto (a bar on a terminal)")
      ->check(CLI::IsMember({"auto", "bar", "lines"}))
      ->capture_default_str();
  cmd->add_option("--table", o->table, "Also write the Markdown table here");
  cmd->add_option("--from", o->from,
                  "Read the runs from runs files instead of making them (several: the shards of "
                  "one campaign)");
  cmd->add_option("--plots", o->plots,
                  "Write the paper's Fig. 6 per problem here: success and median cost over time "
                  "with 99 % intervals, initial solutions (fig6-PROBLEM.png, .svg and .pdf)");

  cmd->add_option("--plot-rows", o->plot_rows,
                  "Draw only these rows (labels, repeatable) in the --plots figures");
  cmd->add_option("--report", o->report,
                  "Write Table I here (Markdown): success and the medians of t_init, c_init and "
                  "c_final with 99 % intervals, c_init against the baselines with Mann-Whitney "
                  "p, and the runs' provenance (with --from, a campaign file gives its settings)");
  cmd->add_option("--baseline", o->baselines,
                  "A row label the report compares every row's c_init with (repeatable; default: "
                  "the campaign file's report.baselines)");
  cmd->add_option("--logs", o->logs,
                  "Also write OMPL benchmark logs here (CAMPAIGN.PROBLEM.log; a runs file gets "
                  "them beside it anyway)");

  auto m = std::make_shared<MergeOptions>();
  CLI::App* merge = cmd->add_subcommand(
      "merge", "Join runs files of one campaign (its shards): reject overlaps and other campaigns");
  merge->add_option("files", m->files, "Runs files")->required();
  merge->add_option("--out", m->out, "Write the joined runs here, in run-list order");
  merge->add_option("--table", m->table, "Also write the Markdown table here");
  merge->add_option("--plots", m->plots, "Write the Fig. 6 plots here");
  merge->callback([m, plots] { runMerge(*m, plots); });

  cmd->callback([o, merge, plots] {
    if (!merge->parsed()) runBench(*o, plots);
  });
}

}  // namespace fdit::cli
