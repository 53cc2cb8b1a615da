#pragma once

// Gallery recipes (gallery/*.yaml; the format is described in gallery/README.md): one figure
// each, with the run(s) it draws and its panels. Loading checks everything a recipe says
// (keys, values, the scenes it names) before anything runs, so a mistake is one message with
// file, line and column.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdit/viz/gallery/panel.h"
#include "fdit/viz/gallery/run_spec.h"

namespace fdit::viz::gallery {

struct RecipePanel {
  std::string stem;                // "fig3-a": the figure and the panel's name
  std::string caption;             // may hold {placeholders} the panel fills from its trace
  std::optional<std::size_t> run;  // index into Recipes::runs
  std::unique_ptr<Panel> panel;
};

struct Recipe {
  std::string file;
  std::string figure;  // file names begin with it
  std::string title, caption;
  std::vector<RecipePanel> panels;
};

// The recipes, and the runs their panels need, each distinct run once (by its cache key).
struct Recipes {
  std::vector<RunSpec> runs;
  std::vector<std::string> run_keys;  // cacheKey of each run
  std::vector<Recipe> recipes;
};

// `text` with every {key} in it replaced by `value`: a panel name's for_each key, a caption's
// placeholders.
std::string substitute(const std::string& text, const std::string& key, const std::string& value);

// `path` is a recipe file or a folder of them (*.yaml, in name order). Scene paths in a recipe
// are relative to its file; the specs hold them relative to the working directory. `only`
// keeps the figures named (UsageError for a name no recipe has).
Recipes loadRecipes(const std::string& path, const std::vector<std::string>& only = {});

}  // namespace fdit::viz::gallery
