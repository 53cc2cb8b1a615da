#include "fdit/viz/gallery/gallery.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "fdit/common/content_hash.h"
#include "fdit/process/child_process.h"
#include "fdit/process/shell_quote.h"
#include "fdit/trace/trace_index.h"
#include "fdit/viz/gallery/index_html.h"
#include "fdit/viz/gallery/read_file.h"
#include "fdit/viz/gallery/recipe.h"

namespace fdit::viz::gallery {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

// Which build planned a trace: the content hash of the fdit binary, kept beside the trace in
// "<trace>.build". A rebuilt planner plans again; the recipe's spec alone cannot tell.
std::string buildStamp(const std::string& trace) {
  return trace + ".build";
}

// A cached trace is reused only when this very build made it and it is whole (a killed gallery
// leaves a cut one).
bool usableTrace(const std::string& path, const std::string& build) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  if (!fs::is_regular_file(buildStamp(path), ec)) return false;
  if (readFile(buildStamp(path), "the build stamp") != build) return false;
  try {
    trace::IndexedTrace t(path);
    return !t.index().truncated() && t.index().count(trace::EventType::kEnd) == 1;
  } catch (const std::exception&) {
    return false;
  }
}

// Why the run stopped, from its end record ("" when there is none).
std::string endReason(const std::string& path) {
  try {
    trace::IndexedTrace t(path);
    if (t.index().records() == 0) return "";
    const trace::Record r = t.readSeq(t.index().records() - 1);
    if (const auto* e = std::get_if<trace::EndEvent>(&r.event)) return e->reason;
  } catch (const std::exception&) {
  }
  return "";
}

// The last few lines of a job's log: its error message.
std::string logTail(const std::string& log) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(line);
  }
  std::string tail;
  for (std::size_t i = lines.size() > 3 ? lines.size() - 3 : 0; i < lines.size(); ++i) {
    tail += (tail.empty() ? "" : " | ") + lines[i];
  }
  return tail.empty() ? "no output; see " + log : tail;
}

std::string fill(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) text = substitute(text, key, value);
  return text;
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

// `args` after `program`, as a command's words.
std::vector<std::string> commandLine(const std::string& program, std::vector<std::string> args) {
  args.insert(args.begin(), program);
  return args;
}

// `args` run by the gallery's fdit, its stdout and stderr into `log`.
process::Command command(const GalleryOptions& o, std::vector<std::string> args,
                         const fs::path& log) {
  process::Command c;
  c.argv = commandLine(o.executable, std::move(args));
  c.output_file = log.string();
  return c;
}

// One recipe panel, in the order of the recipes.
struct PlannedPanel {
  const Recipe* recipe;
  const RecipePanel* panel;
};

// What a job is for: planning run `index` (Recipes::runs) or drawing panel `index`
// (GalleryPlan::panels).
struct JobPurpose {
  enum class Kind { kPlan, kDraw } kind;
  std::size_t index;
  std::string label;  // for progress lines
};

// Phase 1's answer: where every run's files are, and the jobs that make what is missing.
struct GalleryPlan {
  std::string build;                 // the content hash of the fdit that runs the jobs
  std::vector<RunFiles> run_files;   // by run (Recipes::runs)
  std::vector<PlannedPanel> panels;  // every recipe's panels
  std::vector<process::Job> jobs;    // the runs to plan, then every panel's commands
  std::vector<JobPurpose> purpose;   // by job
  std::size_t reused = 0;            // runs whose cached trace is used
};

// The files of the run a panel draws (none for a panel that draws no run).
RunFiles runOf(const GalleryPlan& plan, const RecipePanel& p) {
  return p.run ? plan.run_files[*p.run] : RunFiles{};
}

// Phase 1, plan: the runs, each to be planned unless this build already made a whole trace of
// it (a "reusing" line says so), and the commands of every panel, each to run after the plan of
// its run and after the panel's command before it.
GalleryPlan planGallery(const GalleryOptions& o, const Recipes& all, std::ostream& progress) {
  const fs::path out(o.out), traces = out / "traces", logs = out / "logs";
  fs::create_directories(traces);
  fs::create_directories(logs);
  GalleryPlan plan;
  plan.build = contentHash(readFile(o.executable, "the fdit program"));

  std::vector<std::optional<std::size_t>> plan_job(all.runs.size());
  plan.run_files.resize(all.runs.size());
  for (std::size_t i = 0; i < all.runs.size(); ++i) {
    const RunFiles& files = plan.run_files[i] = runFiles(all.runs[i], traces.string());
    const std::string what = all.runs[i].scene + " " + all.runs[i].planner + " seed " +
                             std::to_string(all.runs[i].seed) + ", " +
                             std::to_string(all.runs[i].batches) + " batches";
    if (!o.replan && usableTrace(files.trace, plan.build) &&
        (files.path.empty() || fs::is_regular_file(files.path))) {
      ++plan.reused;
      progress << "run   " << what << ": reusing " << files.trace << "\n";
      continue;
    }
    fs::remove(buildStamp(files.trace));  // until this build has planned it
    plan_job[i] = plan.jobs.size();
    plan.jobs.push_back({command(o, planArguments(all.runs[i], files),
                                 logs / (fs::path(files.trace).stem().string() + ".log")),
                         {}});
    plan.purpose.push_back({JobPurpose::Kind::kPlan, i, what});
  }

  for (const Recipe& r : all.recipes) {
    for (const RecipePanel& p : r.panels) {
      const auto commands = p.panel->commands(runOf(plan, p), o.out);
      for (std::size_t c = 0; c < commands.size(); ++c) {
        process::Job job{
            command(o, commands[c], logs / (p.stem + "-" + std::to_string(c) + ".log")), {}};
        if (p.run && plan_job[*p.run]) job.after.push_back(*plan_job[*p.run]);
        if (c > 0) job.after.push_back(plan.jobs.size() - 1);  // a panel's commands run in order
        plan.jobs.push_back(std::move(job));
        plan.purpose.push_back({JobPurpose::Kind::kDraw, plan.panels.size(), p.stem});
      }
      plan.panels.push_back({&r, &p});
    }
  }
  return plan;
}

// A run's plan ended: stamp its trace with the build that made it, or report the failure.
void planEnded(const GalleryPlan& plan, std::size_t job, const process::Result& outcome,
               GalleryReport& report, std::ostream& progress) {
  const std::string& label = plan.purpose[job].label;
  if (!outcome.ok()) {
    ++report.failed;
    progress << "run   " << label << ": FAILED: " << logTail(plan.jobs[job].command.output_file)
             << "\n";
    return;
  }
  ++report.planned;
  const std::string& trace = plan.run_files[plan.purpose[job].index].trace;
  std::ofstream(buildStamp(trace)) << plan.build;
  const std::string reason = endReason(trace);
  progress << "run   " << label << ": planned in " << seconds(outcome.seconds) << " -> " << trace
           << "\n";
  if (reason != "batch limit") {
    progress << "      warning: the run ended by '" << reason
             << "', not its batch limit, so it may not repeat exactly; raise run.time\n";
  }
}

// Phase 2, schedule: every job on the pool, a progress line as each run is planned and as each
// panel's last command ends. Returns why each panel failed, by panel ("" when it was drawn).
std::vector<std::string> runPlan(const GalleryOptions& o, const GalleryPlan& plan,
                                 GalleryReport& report, std::ostream& progress) {
  std::vector<std::string> errors(plan.panels.size());
  std::vector<std::size_t> pending(plan.panels.size());  // commands not ended, by panel
  for (const JobPurpose& p : plan.purpose) {
    if (p.kind == JobPurpose::Kind::kDraw) ++pending[p.index];
  }
  std::size_t panels_done = 0;
  auto done = [&](std::size_t j, const process::Result& outcome) {
    if (plan.purpose[j].kind == JobPurpose::Kind::kPlan) {
      return planEnded(plan, j, outcome, report, progress);
    }
    const std::size_t panel = plan.purpose[j].index;
    std::string& error = errors[panel];
    if (!outcome.ran) {
      error = "not drawn: its run failed";
    } else if (!outcome.ok()) {
      error = logTail(plan.jobs[j].command.output_file);
    }
    if (--pending[panel] > 0) return;
    ++panels_done;
    char count[32];
    std::snprintf(count, sizeof count, "[%2zu/%zu] ", panels_done, plan.panels.size());
    progress << count << plan.panels[panel].panel->stem << ": ";
    if (!error.empty()) {
      ++report.failed;
      progress << "FAILED: " << error << "\n";
      return;
    }
    const auto files = plan.panels[panel].panel->panel->files(o.out);
    for (std::size_t f = 0; f < files.size(); ++f) progress << (f ? ", " : "") << files[f];
    progress << " (" << seconds(outcome.seconds) << ")\n";
  };
  process::runJobs(plan.jobs, o.jobs, done);
  return errors;
}

// One panel on the page: the commands that remake it, its files (each checked to be there),
// its caption filled from its run. Counts the files made and any failure in `report`.
IndexPanel collectPanel(const GalleryOptions& o, const Recipes& all, const GalleryPlan& plan,
                        const RecipePanel& p, const std::string& error, GalleryReport& report) {
  IndexPanel ip;
  ip.stem = p.stem;
  ip.error = error;
  const RunFiles run = runOf(plan, p);
  if (p.run) {
    ip.commands.push_back(
        process::shellLine(commandLine(o.program, planArguments(all.runs[*p.run], run))));
  }
  for (const std::vector<std::string>& c : p.panel->commands(run, o.out)) {
    ip.commands.push_back(process::shellLine(commandLine(o.program, c)));
  }
  for (const std::string& file : p.panel->files(o.out)) {
    if (ip.error.empty() && !fs::is_regular_file(file)) {
      ip.error = "the command succeeded but did not write " + file;
      ++report.failed;
    }
    if (ip.error.empty()) report.files.push_back(file);
    ip.files.push_back(fs::path(file).filename().string());
  }
  ip.caption = p.caption;
  if (ip.error.empty() && p.caption.find('{') != std::string::npos) {
    try {
      ip.caption = fill(p.caption, p.panel->captionValues(run));
    } catch (const std::exception& e) {
      ip.error = std::string("caption: ") + e.what();
      ++report.failed;
    }
  }
  return ip;
}

// Phase 3, collect: every figure with its panels, from what the jobs left behind.
std::vector<IndexFigure> collectFigures(const GalleryOptions& o, const Recipes& all,
                                        const GalleryPlan& plan,
                                        const std::vector<std::string>& errors,
                                        GalleryReport& report) {
  std::vector<IndexFigure> figures;
  for (const Recipe& r : all.recipes) {
    IndexFigure f{r.figure, r.title, r.caption, r.file, {}};
    for (std::size_t i = 0; i < plan.panels.size(); ++i) {
      if (plan.panels[i].recipe != &r) continue;
      f.panels.push_back(collectPanel(o, all, plan, *plan.panels[i].panel, errors[i], report));
    }
    figures.push_back(std::move(f));
  }
  return figures;
}

// Phase 4, the page: DIR/index.html with the figures and a footer saying how it was made.
void writeIndex(const GalleryOptions& o, const std::vector<IndexFigure>& figures,
                GalleryReport& report) {
  report.index = (fs::path(o.out) / "index.html").string();
  std::ostringstream footer;
  footer << "Made by " << process::shellLine({o.program, "gallery", o.recipes, "--out", o.out})
         << " in " << seconds(report.seconds) << " with " << o.jobs << " jobs (" << report.planned
         << " runs planned, " << report.reused << " reused).";
  writeIndexHtml(report.index, figures, footer.str());
}

}  // namespace

GalleryReport runGallery(const GalleryOptions& o, std::ostream& progress) {
  const auto t0 = Clock::now();
  const Recipes all = loadRecipes(o.recipes, o.only);
  const GalleryPlan plan = planGallery(o, all, progress);
  GalleryReport report;
  report.reused = plan.reused;
  const std::vector<std::string> errors = runPlan(o, plan, report, progress);
  const std::vector<IndexFigure> figures = collectFigures(o, all, plan, errors, report);
  report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  writeIndex(o, figures, report);
  return report;
}

}  // namespace fdit::viz::gallery
