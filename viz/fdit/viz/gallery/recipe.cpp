#include "fdit/viz/gallery/recipe.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "fdit/common/command_path.h"
#include "fdit/common/limits.h"
#include "fdit/common/usage_error.h"
#include "fdit/scene/scene_file.h"
#include "fdit/viz/render/option_text.h"

namespace fdit::viz::gallery {
namespace fs = std::filesystem;
namespace {

const char* const kPanelCommon[] = {"name", "kind", "caption", "run", "for_each"};

// The most panels one recipe makes (for_each included): each is a process and files, and a
// figure of more panels than this is a typo (for_each: {batch: [1..100000]}).
constexpr std::size_t kMaxPanels = 1000;
// The longest stem (figure-panel) a file name begins with: file names stay below the file
// system's 255 characters with a panel's suffixes ("-step12.png") and the ".xxxxxx.partial"
// an output is first written under.
constexpr std::size_t kMaxStem = 200;

bool isName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
}

RunSpec parseRun(const YamlAccess& y, const YAML::Node& node, const fs::path& recipe_dir) {
  y.requireMap(node, "run");
  y.checkKeys(node,
              {"scene", "instance", "planner", "seed", "batches", "time", "detail", "set", "path"},
              "run");
  RunSpec r;
  const YAML::Node scene = y.require(node, "scene", "run");
  r.scene = commandPath(recipe_dir, y.text(scene, "run.scene"));
  if (node["instance"]) {
    const long i = y.integer(node["instance"], "run.instance");
    if (i < 0) y.fail(node["instance"], "expected an instance 1 or more (0: the default)");
    r.instance = static_cast<int>(i);
  }
  if (!isRegularFile(r.scene)) y.fail(scene, "no scene file " + r.scene);
  scene::loadSceneFile(r.scene, {r.instance});  // its own mistakes, at its own lines
  if (node["planner"]) r.planner = y.text(node["planner"], "run.planner");
  if (r.planner != "fdit" && r.planner != "eit") {
    y.fail(node["planner"], "expected planner fdit or eit (the planners that write traces)");
  }
  if (node["seed"]) {
    const long s = y.integer(node["seed"], "run.seed");
    if (s < 0 || s > 4294967295L) y.fail(node["seed"], "expected a seed from 0 to 4294967295");
    r.seed = static_cast<std::uint32_t>(s);
  }
  const YAML::Node batches = y.require(node, "batches", "run (it makes the run repeatable)");
  const long b = y.integer(batches, "run.batches");
  if (b < 1 || b > 100000) y.fail(batches, "expected batches from 1 to 100000");
  r.batches = static_cast<unsigned>(b);
  if (node["time"]) r.time = y.positive(node["time"], "run.time");
  if (node["detail"]) {
    r.detail = y.text(node["detail"], "run.detail");
    if (r.detail != "full" && r.detail != "summary") {
      y.fail(node["detail"], "expected detail full or summary");
    }
  }
  if (node["path"]) r.path = y.boolean(node["path"], "run.path");
  if (const YAML::Node sets = node["set"]) {
    y.requireMap(sets, "run.set");
    for (const auto& kv : sets) {
      const std::string name = y.key(kv.first, "run.set");
      r.sets.emplace_back(name, y.text(kv.second, "run.set." + name));
    }
  }
  return r;
}

// One panel entry, expanded over its for_each values: (stem suffix values, settings).
struct Expansion {
  std::string key;
  std::vector<YAML::Node> values;
};

// Every {name} in `text`.
std::vector<std::string> placeholdersIn(const std::string& text) {
  std::vector<std::string> names;
  for (auto open = text.find('{'); open != std::string::npos; open = text.find('{', open + 1)) {
    const auto close = text.find('}', open);
    if (close == std::string::npos) break;
    names.push_back(text.substr(open + 1, close - open - 1));
  }
  return names;
}

class RecipeLoader {
 public:
  explicit RecipeLoader(Recipes& out) : out_(out) {}

  Recipe load(const std::string& file) {
    const YamlAccess y(file);
    const YAML::Node root = y.parse(readBoundedFile(file, "the recipe"));
    if (!root || root.IsNull()) throw InputError({file}, "the recipe is empty");
    y.requireMap(root, "the recipe");
    y.checkKeys(root, {"figure", "title", "caption", "run", "defaults", "panels"}, "the recipe");
    Recipe recipe;
    recipe.file = file;
    const YAML::Node figure = y.require(root, "figure", "the recipe");
    recipe.figure = y.text(figure, "figure");
    if (!isName(recipe.figure) || recipe.figure.size() > kMaxStem) {
      y.fail(figure,
             "expected a figure name of a-z, 0-9, '-' and '_' (it begins file names), at "
             "most " +
                 std::to_string(kMaxStem) + " characters");
    }
    if (!figures_.insert(recipe.figure).second) {
      y.fail(figure, "figure '" + recipe.figure + "' is also made by another recipe");
    }
    if (root["title"]) recipe.title = y.text(root["title"], "title");
    if (root["caption"]) recipe.caption = y.text(root["caption"], "caption");
    const fs::path dir = fs::path(file).parent_path();
    std::optional<std::size_t> run;
    if (root["run"]) run = addRun(parseRun(y, root["run"], dir));
    const YAML::Node defaults = root["defaults"];
    if (defaults) y.requireMap(defaults, "defaults");

    const YAML::Node panels = y.require(root, "panels", "the recipe");
    if (!panels.IsSequence() || panels.size() == 0) {
      y.fail(panels, "expected panels to be a list of one or more panels");
    }
    for (const YAML::Node& p : panels) addPanels(y, p, defaults, dir, run, recipe);
    return recipe;
  }

 private:
  std::size_t addRun(RunSpec spec) {
    const std::string key = cacheKey(spec);
    const auto it = std::find(out_.run_keys.begin(), out_.run_keys.end(), key);
    if (it != out_.run_keys.end()) return static_cast<std::size_t>(it - out_.run_keys.begin());
    out_.runs.push_back(std::move(spec));
    out_.run_keys.push_back(key);
    return out_.runs.size() - 1;
  }

  void addPanels(const YamlAccess& y, const YAML::Node& p, const YAML::Node& defaults,
                 const fs::path& dir, std::optional<std::size_t> run, Recipe& recipe) {
    y.requireMap(p, "a panel");
    const YAML::Node name_node = y.require(p, "name", "the panel");
    const std::string name = y.text(name_node, "name");
    std::optional<Expansion> each;
    if (const YAML::Node f = p["for_each"]) {
      y.requireMap(f, "for_each");
      if (f.size() != 1) y.fail(f, "expected for_each to name one setting and its values");
      const auto kv = *f.begin();
      each = Expansion{y.key(kv.first, "for_each"), {}};
      if (!kv.second.IsSequence() || kv.second.size() == 0) {
        y.fail(kv.second, "expected a list of values for for_each." + each->key);
      }
      if (kv.second.size() + recipe.panels.size() > kMaxPanels) {
        y.fail(kv.second, "for_each." + each->key + " lists " + std::to_string(kv.second.size()) +
                              " values; a recipe makes at most " + std::to_string(kMaxPanels) +
                              " panels (each one a process), " +
                              std::to_string(recipe.panels.size()) + " before this one");
      }
      for (const YAML::Node& v : kv.second) each->values.push_back(v);
      if (name.find("{" + each->key + "}") == std::string::npos) {
        y.fail(name_node, "a panel with for_each." + each->key + " needs {" + each->key +
                              "} in its name, so each file gets its own");
      }
    }
    const std::string kind = p["kind"] ? y.text(p["kind"], "kind") : "slice";
    const PanelParser parser = panelParser(y, p["kind"] ? p["kind"] : p, kind);
    if (p["run"]) run = addRun(parseRun(y, p["run"], dir));
    const std::string caption = p["caption"] ? y.text(p["caption"], "caption") : "";

    const std::size_t copies = each ? each->values.size() : 1;
    for (std::size_t c = 0; c < copies; ++c) {
      PanelSource source{y, "", {}, p};
      auto set = [&source](const std::string& key, const YAML::Node& value) {
        for (auto& kv : source.settings) {
          if (kv.first == key) {
            kv.second = value;
            return;
          }
        }
        source.settings.emplace_back(key, value);
      };
      if (defaults) {
        for (const auto& kv : defaults) set(y.key(kv.first, "the panel defaults"), kv.second);
      }
      for (const auto& kv : p) {
        const std::string key = y.key(kv.first, "a panel");
        if (std::find(std::begin(kPanelCommon), std::end(kPanelCommon), key) ==
            std::end(kPanelCommon)) {
          set(key, kv.second);
        }
      }
      std::string panel_name = name, panel_caption = caption;
      if (each) {
        const std::string value = y.text(each->values[c], "for_each." + each->key);
        set(each->key, each->values[c]);
        panel_name = substitute(panel_name, each->key, value);
      }
      if (!isName(panel_name)) {
        y.fail(name_node,
               "expected a panel name of a-z, 0-9, '-' and '_', got '" + panel_name + "'");
      }
      source.stem = recipe.figure + "-" + panel_name;
      if (source.stem.size() > kMaxStem) {
        y.fail(name_node, "the panel's files would begin with a name of " +
                              std::to_string(source.stem.size()) + " characters (figure-panel); " +
                              "at most " + std::to_string(kMaxStem) +
                              " keep them within the file system's 255 with their suffixes");
      }
      if (!stems_.insert(source.stem).second) {
        y.fail(name_node, "two panels would both write " + source.stem + ".*");
      }
      if (recipe.panels.size() == kMaxPanels) {
        y.fail(name_node, "a recipe makes at most " + std::to_string(kMaxPanels) +
                              " panels (each one a process); this is one more");
      }
      RecipePanel panel;
      panel.stem = source.stem;
      panel.panel = parser(source);
      const auto known = panel.panel->placeholders();
      for (const std::string& key : placeholdersIn(panel_caption)) {
        if (std::find(known.begin(), known.end(), key) == known.end()) {
          std::string list;
          for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
          y.fail(p["caption"], "the caption's {" + key + "} is not something this panel knows; " +
                                   "it fills " + (list.empty() ? "none" : list));
        }
      }
      panel.caption = panel_caption;
      if (panel.panel->needsRun()) {
        if (!run)
          y.fail(p, "panel " + source.stem + " needs a run: give the recipe or the panel one");
        panel.run = run;
      }
      recipe.panels.push_back(std::move(panel));
    }
  }

  Recipes& out_;
  std::set<std::string> figures_, stems_;
};

}  // namespace

std::string substitute(const std::string& text, const std::string& key, const std::string& value) {
  std::string out = text;
  const std::string token = "{" + key + "}";
  for (auto at = out.find(token); at != std::string::npos;
       at = out.find(token, at + value.size())) {
    out.replace(at, token.size(), value);
  }
  return out;
}

Recipes loadRecipes(const std::string& path, const std::vector<std::string>& only) {
  std::vector<std::string> files;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    for (const auto& entry : fs::directory_iterator(path, ec)) {
      if (entry.is_regular_file(ec) && entry.path().extension() == ".yaml") {
        files.push_back(entry.path().string());
      }
    }
    if (ec) throw UsageError("cannot list the recipes in " + path + ": " + ec.message());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw UsageError("no recipes (*.yaml) in " + path);
  } else if (isRegularFile(path)) {
    files.push_back(path);
  } else {
    throw UsageError("no recipe file or folder " + path);
  }
  Recipes all;
  RecipeLoader loader(all);
  std::vector<Recipe> loaded;
  for (const std::string& f : files) loaded.push_back(loader.load(f));
  for (const std::string& name : only) {
    const bool known = std::any_of(loaded.begin(), loaded.end(),
                                   [&name](const Recipe& r) { return r.figure == name; });
    if (!known) {
      std::string names;
      for (const Recipe& r : loaded) names += (names.empty() ? "" : ", ") + r.figure;
      throw UsageError("--only " + name + ": no recipe makes that figure; they make " + names);
    }
  }
  // Keep the figures asked for, and of the runs only those their panels use.
  Recipes kept;
  std::vector<std::optional<std::size_t>> renumbered(all.runs.size());
  for (Recipe& r : loaded) {
    if (!only.empty() && std::find(only.begin(), only.end(), r.figure) == only.end()) continue;
    for (RecipePanel& p : r.panels) {
      if (!p.run) continue;
      std::optional<std::size_t>& to = renumbered[*p.run];
      if (!to) {
        to = kept.runs.size();
        kept.runs.push_back(all.runs[*p.run]);
        kept.run_keys.push_back(all.run_keys[*p.run]);
      }
      p.run = to;
    }
    kept.recipes.push_back(std::move(r));
  }
  return kept;
}

}  // namespace fdit::viz::gallery
