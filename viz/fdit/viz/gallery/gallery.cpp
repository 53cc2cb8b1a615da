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
  for (const auto& [key, value] : values) {
    const std::string token = "{" + key + "}";
    for (auto at = text.find(token); at != std::string::npos;
         at = text.find(token, at + value.size())) {
      text.replace(at, token.size(), value);
    }
  }
  return text;
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

// `args` run by the gallery's fdit, its stdout and stderr into `log`.
process::Command command(const GalleryOptions& o, std::vector<std::string> args,
                         const fs::path& log) {
  process::Command c;
  c.argv = std::move(args);
  c.argv.insert(c.argv.begin(), o.executable);
  c.output_file = log.string();
  return c;
}

struct PanelWork {
  const Recipe* recipe;
  const RecipePanel* panel;
  std::vector<std::size_t> jobs;  // its render jobs
  std::size_t pending = 0;
  std::string error;
};

}  // namespace

GalleryReport runGallery(const GalleryOptions& o, std::ostream& progress) {
  const auto t0 = Clock::now();
  const Recipes all = loadRecipes(o.recipes, o.only);
  const fs::path out(o.out), traces = out / "traces", logs = out / "logs";
  fs::create_directories(traces);
  fs::create_directories(logs);
  GalleryReport report;
  const std::string build = contentHash(readFile(o.executable, "the fdit program"));

  // The runs, each planned unless this build already made a whole trace of it.
  std::vector<RunFiles> files_of(all.runs.size());
  std::vector<std::optional<std::size_t>> plan_job(all.runs.size());
  std::vector<process::Job> jobs;
  std::vector<std::string> job_label;
  std::map<std::size_t, std::size_t> run_of_job;
  for (std::size_t i = 0; i < all.runs.size(); ++i) {
    files_of[i] = runFiles(all.runs[i], traces.string());
    const std::string& trace = files_of[i].trace;
    const std::string what = all.runs[i].scene + " " + all.runs[i].planner + " seed " +
                             std::to_string(all.runs[i].seed) + ", " +
                             std::to_string(all.runs[i].batches) + " batches";
    if (!o.replan && usableTrace(trace, build) &&
        (files_of[i].path.empty() || fs::is_regular_file(files_of[i].path))) {
      ++report.reused;
      progress << "run   " << what << ": reusing " << trace << "\n";
      continue;
    }
    fs::remove(buildStamp(trace));  // until this build has planned it
    plan_job[i] = jobs.size();
    run_of_job[jobs.size()] = i;
    jobs.push_back({command(o, planArguments(all.runs[i], files_of[i]),
                            logs / (fs::path(trace).stem().string() + ".log")),
                    {}});
    job_label.push_back(what);
  }

  std::vector<PanelWork> work;
  std::map<std::size_t, std::size_t> panel_of_job;
  for (const Recipe& r : all.recipes) {
    for (const RecipePanel& p : r.panels) {
      PanelWork w{&r, &p, {}, 0, ""};
      const RunFiles run = p.run ? files_of[*p.run] : RunFiles{};
      const auto commands = p.panel->commands(run, o.out);
      for (std::size_t c = 0; c < commands.size(); ++c) {
        process::Job job{
            command(o, commands[c], logs / (p.stem + "-" + std::to_string(c) + ".log")), {}};
        if (p.run && plan_job[*p.run]) job.after.push_back(*plan_job[*p.run]);
        if (c > 0) job.after.push_back(jobs.size() - 1);  // a panel's commands run in order
        w.jobs.push_back(jobs.size());
        panel_of_job[jobs.size()] = work.size();
        jobs.push_back(std::move(job));
        job_label.push_back(p.stem);
      }
      w.pending = w.jobs.size();
      work.push_back(std::move(w));
    }
  }

  std::size_t panels_done = 0;
  const std::size_t panel_count = work.size();
  auto done = [&](std::size_t j, const process::Result& outcome) {
    if (const auto run = run_of_job.find(j); run != run_of_job.end()) {
      const std::size_t i = run->second;
      if (!outcome.ok()) {
        ++report.failed;
        progress << "run   " << job_label[j] << ": FAILED: " << logTail(jobs[j].command.output_file)
                 << "\n";
        return;
      }
      ++report.planned;
      std::ofstream(buildStamp(files_of[i].trace)) << build;
      const std::string reason = endReason(files_of[i].trace);
      progress << "run   " << job_label[j] << ": planned in " << seconds(outcome.seconds) << " -> "
               << files_of[i].trace << "\n";
      if (reason != "batch limit") {
        progress << "      warning: the run ended by '" << reason
                 << "', not its batch limit, so it may not repeat exactly; raise run.time\n";
      }
      return;
    }
    PanelWork& w = work[panel_of_job.at(j)];
    if (!outcome.ran) {
      w.error = "not drawn: its run failed";
    } else if (!outcome.ok()) {
      w.error = logTail(jobs[j].command.output_file);
    }
    if (--w.pending > 0) return;
    ++panels_done;
    char count[32];
    std::snprintf(count, sizeof count, "[%2zu/%zu] ", panels_done, panel_count);
    progress << count << w.panel->stem << ": ";
    if (!w.error.empty()) {
      ++report.failed;
      progress << "FAILED: " << w.error << "\n";
      return;
    }
    const auto files = w.panel->panel->files(o.out);
    for (std::size_t f = 0; f < files.size(); ++f) progress << (f ? ", " : "") << files[f];
    progress << " (" << seconds(outcome.seconds) << ")\n";
  };
  process::runJobs(jobs, o.jobs, done);

  // The page: every figure with its panels, captions filled from the traces.
  std::vector<IndexFigure> figures;
  for (const Recipe& r : all.recipes) {
    IndexFigure f{r.figure, r.title, r.caption, r.file, {}};
    for (const PanelWork& w : work) {
      if (w.recipe != &r) continue;
      const RecipePanel& p = *w.panel;
      IndexPanel ip;
      ip.stem = p.stem;
      ip.error = w.error;
      const RunFiles run = p.run ? files_of[*p.run] : RunFiles{};
      if (p.run) {
        std::vector<std::string> plan = planArguments(all.runs[*p.run], run);
        plan.insert(plan.begin(), o.program);
        ip.commands.push_back(process::shellLine(plan));
      }
      for (std::vector<std::string> c : p.panel->commands(run, o.out)) {
        c.insert(c.begin(), o.program);
        ip.commands.push_back(process::shellLine(c));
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
      f.panels.push_back(std::move(ip));
    }
    figures.push_back(std::move(f));
  }
  report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  report.index = (out / "index.html").string();
  std::ostringstream footer;
  footer << "Made by " << process::shellLine({o.program, "gallery", o.recipes, "--out", o.out})
         << " in " << seconds(report.seconds) << " with " << o.jobs << " jobs (" << report.planned
         << " runs planned, " << report.reused << " reused).";
  writeIndexHtml(report.index, figures, footer.str());
  return report;
}

}  // namespace fdit::viz::gallery
