#pragma once

// `fdit gallery`: plans every run the recipes need (or reuses its cached trace), draws every
// panel with the command the recipe implies, side by side, and writes DIR/index.html. Each run
// is a child process of `plan_executable` and each drawing command one of `executable` (or of
// the program `executables` names for its command), so the command printed under a figure is
// the one that made it. A cached trace (DIR/traces) is
// reused only if it is whole and the same planning binary (by content) planned it.

#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace fdit::viz::gallery {

struct GalleryOptions {
  std::string recipes = "gallery";  // a recipe file or a folder of them
  std::string out = "out/gallery";
  std::vector<std::string> only;  // figure names; empty: every recipe
  unsigned jobs = 2;              // processes at once
  bool replan = false;            // plan again even when a cached trace exists
  std::string executable;         // the program that runs the drawing commands (fdit-draw)
  // The program that runs a command (first word: "render3d") when it is not `executable`
  // (fdit-draw3d), so that no child pays a hop from one program to another.
  std::map<std::string, std::string> executables;
  std::string plan_executable;   // the program that runs `plan` (fdit)
  std::string program = "fdit";  // how the printed commands name it
};

struct GalleryReport {
  std::vector<std::string> files;  // every image written, in recipe order
  std::size_t failed = 0;          // panels (and runs) that failed
  std::size_t planned = 0, reused = 0;
  std::string index;  // the page
  double seconds = 0;
};

// One progress line per run and per panel goes to `progress`. Recipe mistakes are InputError
// before anything runs; a run or panel that fails is reported, the rest still made.
GalleryReport runGallery(const GalleryOptions& options, std::ostream& progress);

}  // namespace fdit::viz::gallery
