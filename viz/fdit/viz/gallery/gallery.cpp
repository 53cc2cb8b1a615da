#include "fdit/viz/gallery/gallery.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "fdit/common/content_hash.h"
#include "fdit/common/folder_lock.h"
#include "fdit/common/limits.h"
#include "fdit/common/output_file.h"
#include "fdit/process/child_process.h"
#include "fdit/process/shell_quote.h"
#include "fdit/trace/trace_index.h"
#include "fdit/viz/gallery/index_html.h"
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
  if (readBoundedFile(buildStamp(path), "the build stamp") != build) return false;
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

// Why a job failed: its log's last lines, after "killed by SIGSEGV" (or "timed out", or an
// exit code other than fdit's own 1 and 2) when it did not end by an error of its own.
std::string failure(const process::Result& outcome, const std::string& log) {
  const bool plain = outcome.signal == 0 && !outcome.timed_out && outcome.exit_code <= 2;
  return plain ? logTail(log) : outcome.describe() + ": " + logTail(log);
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

// `args` run by `program`, its stdout and stderr into `log`.
process::Command command(const std::string& program, std::vector<std::string> args,
                         const fs::path& log) {
  process::Command c;
  c.argv = commandLine(program, std::move(args));
  c.output_file = log.string();
  return c;
}

// The program that runs the drawing command `args`.
const std::string& drawingProgram(const GalleryOptions& o, const std::vector<std::string>& args) {
  if (!args.empty()) {
    const auto it = o.executables.find(args.front());
    if (it != o.executables.end()) return it->second;
  }
  return o.executable;
}

// One recipe panel, in the order of the recipes.
struct PlannedPanel {
  std::size_t recipe;  // index into Recipes::recipes
  const RecipePanel* panel;
};

// Phase 1's answer: where every run's files are, and the runs to plan.
struct GalleryPlan {
  std::string build;                     // the content hash of the fdit that runs the jobs
  std::vector<RunFiles> run_files;       // by run (Recipes::runs)
  std::vector<PlannedPanel> panels;      // every recipe's panels
  std::vector<process::Job> plans;       // the runs to plan
  std::vector<std::size_t> planned_run;  // by plan job: its run (Recipes::runs)
  std::vector<std::string> run_label;    // by run, for progress lines
  std::vector<bool> run_ok;              // by run: its trace is there (reused or planned)
  std::size_t reused = 0;                // runs whose cached trace is used
};

// The files of the run a panel draws (none for a panel that draws no run).
RunFiles runOf(const GalleryPlan& plan, const RecipePanel& p) {
  return p.run ? plan.run_files[*p.run] : RunFiles{};
}

// Phase 1, plan: the runs, each to be planned unless this build already made a whole trace of
// it (a "reusing" line says so), and every recipe's panels.
GalleryPlan planGallery(const GalleryOptions& o, const Recipes& all, std::ostream& progress) {
  const fs::path out(o.out), traces = out / "traces", logs = out / "logs";
  createOutputFolder(traces.string());
  createOutputFolder(logs.string());
  GalleryPlan plan;
  plan.build = fileContentHash(o.plan_executable, "the fdit program");

  plan.run_files.resize(all.runs.size());
  plan.run_label.resize(all.runs.size());
  plan.run_ok.assign(all.runs.size(), true);
  for (std::size_t i = 0; i < all.runs.size(); ++i) {
    const RunFiles& files = plan.run_files[i] = runFiles(all.runs[i], traces.string());
    const std::string what = plan.run_label[i] =
        all.runs[i].scene + " " + all.runs[i].planner + " seed " +
        std::to_string(all.runs[i].seed) + ", " + std::to_string(all.runs[i].batches) + " batches";
    if (!o.replan && usableTrace(files.trace, plan.build) &&
        (files.path.empty() || fs::is_regular_file(files.path))) {
      ++plan.reused;
      progress << "run   " << what << ": reusing " << files.trace << "\n";
      continue;
    }
    fs::remove(buildStamp(files.trace));  // until this build has planned it
    plan.planned_run.push_back(i);
    plan.plans.push_back({command(o.plan_executable, planArguments(all.runs[i], files),
                                  logs / (fs::path(files.trace).stem().string() + ".log")),
                          {}});
  }
  for (std::size_t r = 0; r < all.recipes.size(); ++r) {
    for (const RecipePanel& p : all.recipes[r].panels) plan.panels.push_back({r, &p});
  }
  return plan;
}

// A run's plan ended: stamp its trace with the build that made it, or report the failure.
void planEnded(GalleryPlan& plan, std::size_t job, const process::Result& outcome,
               GalleryReport& report, std::ostream& progress) {
  const std::size_t run = plan.planned_run[job];
  const std::string& label = plan.run_label[run];
  if (!outcome.ok()) {
    ++report.failed;
    plan.run_ok[run] = false;
    progress << "run   " << label
             << ": FAILED: " << failure(outcome, plan.plans[job].command.output_file) << "\n";
    return;
  }
  ++report.planned;
  const std::string& trace = plan.run_files[run].trace;
  std::ofstream(buildStamp(trace)) << plan.build;
  const std::string reason = endReason(trace);
  progress << "run   " << label << ": planned in " << seconds(outcome.seconds) << " -> " << trace
           << "\n";
  if (reason != "batch limit") {
    progress << "      warning: the run ended by '" << reason
             << "', not its batch limit, so it may not repeat exactly; raise run.time\n";
  }
}

// Phase 3, scale: what each figure's panels share, from their runs (a panel whose run failed,
// or that cannot be read, has no say; its drawing reports why).
std::vector<FigureScale> figureScales(const Recipes& all, const GalleryPlan& plan) {
  std::vector<FigureScale> scales(all.recipes.size());
  for (const PlannedPanel& p : plan.panels) {
    if (p.panel->run && !plan.run_ok[*p.panel->run]) continue;
    std::optional<double> decades;
    try {
      decades = p.panel->panel->arrowDecades(runOf(plan, *p.panel));
    } catch (const std::exception&) {
    }
    if (!decades) continue;
    std::optional<double>& shared = scales[p.recipe].arrow_decades;
    shared = std::max(shared.value_or(0.0), *decades);
  }
  return scales;
}

// Phases 2 and 4, schedule: the runs to plan, then every panel's commands (each after the one
// before it), on the shared process pool, a progress line as each run is planned and as each
// panel's last command ends. Fills every panel's commands and why each failed ("" when drawn).
struct Drawn {
  std::vector<std::vector<std::vector<std::string>>> commands;  // by panel
  std::vector<std::string> errors;                              // by panel
};

Drawn runPlan(const GalleryOptions& o, const Recipes& all, GalleryPlan& plan, GalleryReport& report,
              std::ostream& progress) {
  process::runJobs(plan.plans, o.jobs, [&](std::size_t j, const process::Result& outcome) {
    planEnded(plan, j, outcome, report, progress);
  });
  const std::vector<FigureScale> scales = figureScales(all, plan);

  Drawn drawn;
  drawn.commands.resize(plan.panels.size());
  drawn.errors.resize(plan.panels.size());
  const fs::path logs = fs::path(o.out) / "logs";
  std::vector<process::Job> jobs;
  std::vector<std::size_t> job_panel;
  std::vector<std::size_t> pending(plan.panels.size());  // commands not ended, by panel
  std::size_t panels_done = 0;
  auto finish = [&](std::size_t panel) {
    ++panels_done;
    char count[32];
    std::snprintf(count, sizeof count, "[%2zu/%zu] ", panels_done, plan.panels.size());
    progress << count << plan.panels[panel].panel->stem << ": ";
    const std::string& error = drawn.errors[panel];
    if (!error.empty()) {
      ++report.failed;
      progress << "FAILED: " << error << "\n";
      return false;
    }
    return true;
  };
  for (std::size_t i = 0; i < plan.panels.size(); ++i) {
    const RecipePanel& p = *plan.panels[i].panel;
    drawn.commands[i] = p.panel->commands(runOf(plan, p), o.out, scales[plan.panels[i].recipe]);
    if (p.run && !plan.run_ok[*p.run]) {
      drawn.errors[i] = "not drawn: its run failed";
      finish(i);
      continue;
    }
    for (std::size_t c = 0; c < drawn.commands[i].size(); ++c) {
      process::Job job{command(drawingProgram(o, drawn.commands[i][c]), drawn.commands[i][c],
                               logs / (p.stem + "-" + std::to_string(c) + ".log")),
                       {}};
      if (c > 0) job.after.push_back(jobs.size() - 1);  // a panel's commands run in order
      jobs.push_back(std::move(job));
      job_panel.push_back(i);
      ++pending[i];
    }
  }
  process::runJobs(jobs, o.jobs, [&](std::size_t j, const process::Result& outcome) {
    const std::size_t panel = job_panel[j];
    std::string& error = drawn.errors[panel];
    if (!outcome.ran) {
      if (error.empty()) error = "not drawn: a command before failed";
    } else if (!outcome.ok()) {
      error = failure(outcome, jobs[j].command.output_file);
    }
    if (--pending[panel] > 0) return;
    if (!finish(panel)) return;
    const auto files = plan.panels[panel].panel->panel->files(o.out);
    for (std::size_t f = 0; f < files.size(); ++f) progress << (f ? ", " : "") << files[f];
    progress << " (" << seconds(outcome.seconds) << ")\n";
  });
  return drawn;
}

// One panel on the page: the commands that remake it, its files (each checked to be there),
// its caption filled from its run. Counts the files made and any failure in `report`.
IndexPanel collectPanel(const GalleryOptions& o, const Recipes& all, const GalleryPlan& plan,
                        const RecipePanel& p, const std::vector<std::vector<std::string>>& commands,
                        const std::string& error, GalleryReport& report) {
  IndexPanel ip;
  ip.stem = p.stem;
  ip.error = error;
  const RunFiles run = runOf(plan, p);
  if (p.run) {
    ip.commands.push_back(
        process::shellLine(commandLine(o.program, planArguments(all.runs[*p.run], run))));
  }
  for (const std::vector<std::string>& c : commands) {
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

// Phase 5, collect: every figure with its panels, from what the jobs left behind.
std::vector<IndexFigure> collectFigures(const GalleryOptions& o, const Recipes& all,
                                        const GalleryPlan& plan, const Drawn& drawn,
                                        GalleryReport& report) {
  std::vector<IndexFigure> figures;
  for (std::size_t r = 0; r < all.recipes.size(); ++r) {
    const Recipe& recipe = all.recipes[r];
    IndexFigure f{recipe.figure, recipe.title, recipe.caption, recipe.file, {}};
    for (std::size_t i = 0; i < plan.panels.size(); ++i) {
      if (plan.panels[i].recipe != r) continue;
      f.panels.push_back(collectPanel(o, all, plan, *plan.panels[i].panel, drawn.commands[i],
                                      drawn.errors[i], report));
    }
    figures.push_back(std::move(f));
  }
  return figures;
}

// Whether an entry of an earlier index still shows what is there: every file of its drawn panels.
bool stillThere(const GalleryOptions& o, const IndexFigure& f) {
  for (const IndexPanel& p : f.panels) {
    if (!p.error.empty()) continue;
    for (const std::string& file : p.files) {
      if (!fs::is_regular_file(fs::path(o.out) / file)) return false;
    }
  }
  return true;
}

// Phase 6, the page: DIR/index.html with the figures and a footer saying how it was made, and
// DIR/index.json beside it. With --only, the figures not redrawn keep their entries from the
// index before (where their files are still there), in the recipes' order.
void writeIndex(const GalleryOptions& o, std::vector<IndexFigure> figures, GalleryReport& report,
                std::ostream& progress) {
  const fs::path out(o.out);
  report.index = (out / "index.html").string();
  const std::string manifest = (out / "index.json").string();
  std::size_t kept = 0;
  if (!o.only.empty() && fs::is_regular_file(manifest)) {
    try {
      for (IndexFigure& old : readIndexManifest(manifest)) {
        const bool redrawn = std::any_of(figures.begin(), figures.end(), [&](const IndexFigure& f) {
          return f.figure == old.figure;
        });
        if (redrawn || !stillThere(o, old)) continue;
        figures.push_back(std::move(old));
        ++kept;
      }
    } catch (const std::exception& e) {
      progress << "      warning: " << e.what() << "; the index lists only the figures drawn now\n";
    }
    // A folder of recipes loads in file-name order: the index of a whole gallery has that order.
    std::stable_sort(figures.begin(), figures.end(),
                     [](const IndexFigure& a, const IndexFigure& b) {
                       return fs::path(a.recipe).filename() < fs::path(b.recipe).filename();
                     });
  }
  std::vector<std::string> made = {o.program, "gallery", o.recipes, "--out", o.out};
  if (!o.only.empty()) {
    std::string names;
    for (const std::string& n : o.only) names += (names.empty() ? "" : ",") + n;
    made.insert(made.end(), {"--only", names});
  }
  std::ostringstream footer;
  footer << "Made by " << process::shellLine(made) << " in " << seconds(report.seconds) << " with "
         << o.jobs << " jobs (" << report.planned << " runs planned, " << report.reused
         << " reused)";
  if (kept > 0) {
    footer << "; " << kept << (kept == 1 ? " figure" : " figures")
           << " kept as an earlier run drew them";
  }
  footer << ".";
  writeIndexManifest(manifest, figures);
  writeIndexHtml(report.index, figures, footer.str());
}

// The one output check before anything runs: no file the gallery or its jobs write (a figure,
// a run's trace or path, the index) replaces a recipe or a scene, is a device, or is too long
// a name.
void checkGalleryOutputs(const GalleryOptions& o, const Recipes& all) {
  const fs::path out(o.out);
  std::vector<NamedFile> inputs, outputs{{"the index", (out / "index.html").string()},
                                         {"the index", (out / "index.json").string()}};
  for (const Recipe& r : all.recipes) {
    inputs.push_back({"the recipe", r.file});
    for (const RecipePanel& p : r.panels) {
      for (const std::string& f : p.panel->files(o.out)) {
        outputs.push_back({"panel " + p.stem + " (--out)", f});
      }
    }
  }
  for (const RunSpec& run : all.runs) {
    inputs.push_back({"a recipe's scene", run.scene});
    const RunFiles files = runFiles(run, (out / "traces").string());
    outputs.push_back({"a run's trace (--out)", files.trace});
    outputs.push_back({"a run's path (--out)", files.path});
  }
  refuseOutputsOverInputs(outputs, inputs);
}

}  // namespace

GalleryReport runGallery(const GalleryOptions& o, std::ostream& progress) {
  const auto t0 = Clock::now();
  const Recipes all = loadRecipes(o.recipes, o.only);
  checkGalleryOutputs(o, all);
  createOutputFolder(o.out);
  const FolderLock lock(o.out, "fdit gallery");
  GalleryPlan plan = planGallery(o, all, progress);
  GalleryReport report;
  report.reused = plan.reused;
  const Drawn drawn = runPlan(o, all, plan, report, progress);
  std::vector<IndexFigure> figures = collectFigures(o, all, plan, drawn, report);
  report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  writeIndex(o, std::move(figures), report, progress);
  return report;
}

}  // namespace fdit::viz::gallery
