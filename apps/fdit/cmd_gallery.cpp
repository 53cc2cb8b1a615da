#include <CLI/CLI.hpp>
#include <iostream>
#include <thread>

#include "commands.h"
#include "fdit/cli/number_checks.h"
#include "fdit/process/self_executable.h"
#include "fdit/viz/gallery/gallery.h"
#include "programs.h"

namespace fdit::cli {
void addGalleryCommand(CLI::App& app) {
  auto o = std::make_shared<viz::gallery::GalleryOptions>();
  o->jobs = std::max(1u, std::thread::hardware_concurrency());
  CLI::App* cmd = addCommand(app, "gallery");
  cmd->add_option("recipes", o->recipes, "A recipe file or a folder of them (gallery/*.yaml)")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Folder for the figures, traces/ and index.html")
      ->capture_default_str();
  cmd->add_option("--only", o->only, "Only these figures (the recipes' `figure` names)")
      ->delimiter(',');
  cmd->add_option("-j,--jobs", o->jobs, "Processes at once (default: the cores)")
      ->check(wholeNumber(1, 1024));
  cmd->add_flag("--replan", o->replan, "Plan every run again, even with a cached trace");
  cmd->callback([o, cmd] {
    o->executable = process::selfExecutable();            // fdit-draw, for the drawing children
    o->executables["render3d"] = programFor("render3d");  // fdit-draw3d, for the 3D ones
    o->plan_executable = planningProgram();               // fdit, for `fdit plan`
    // Commands in index.html name fdit the way it was called here.
    o->program = cmd->get_parent()->get_name().empty() ? "fdit" : cmd->get_parent()->get_name();
    const auto report = viz::gallery::runGallery(*o, std::cout);
    std::cout << "index " << report.index << ": " << report.files.size() << " files, "
              << report.failed << " failed, " << report.planned << " runs planned, "
              << report.reused << " reused, " << report.seconds << " s\n";
    if (report.failed > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace fdit::cli
