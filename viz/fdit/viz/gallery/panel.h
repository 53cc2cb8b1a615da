#pragma once

// One panel of a gallery figure: an image (or a few) drawn by one `fdit` command. Each panel
// kind (`kind:` in a recipe) reads its own settings and says which command draws it; the
// gallery runs that command, so the command it prints is the one that made the file.
//
// Adding a kind: write a parser `std::unique_ptr<Panel> parseXxxPanel(const PanelSource&)` in
// its own file and add it to the table in panel_kinds.cpp. See gallery/README.md.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fdit/common/yaml_access.h"
#include "fdit/viz/gallery/run_spec.h"

namespace fdit::viz::gallery {

// What the panels of one figure share so that they compare side by side, worked out from the
// figure's runs once they exist and before any panel is drawn (gallery.cpp).
struct FigureScale {
  // The log arrow scale's range every slice panel of the figure draws its charges on: the
  // widest any of them needs (Panel::arrowDecades). Unset: each panel its own.
  std::optional<double> arrow_decades;
};

class Panel {
 public:
  virtual ~Panel() = default;

  // Whether the commands need the figure's run (its trace, its path file with `path: true`);
  // a kind that draws a scene alone says false.
  virtual bool needsRun() const { return true; }
  // The commands (arguments after `fdit`) that draw the panel from `run` (empty files when
  // !needsRun()) into `files(dir)`, on the figure's shared `scale`. They run in order, each
  // once the one before succeeded.
  virtual std::vector<std::vector<std::string>> commands(const RunFiles& run,
                                                         const std::string& dir,
                                                         const FigureScale& scale) const = 0;
  // The decades of the log arrow scale this panel's charge arrows span on their own, read from
  // its run; nullopt when it draws none or the recipe fixes its scale (arrow_decades).
  virtual std::optional<double> arrowDecades(const RunFiles& run) const {
    (void)run;
    return std::nullopt;
  }
  // The files the command writes, in `dir`; their names say which figure they belong to.
  virtual std::vector<std::string> files(const std::string& dir) const = 0;
  // Values for the caption's {placeholders}, read from the run once it exists.
  virtual std::map<std::string, std::string> captionValues(const RunFiles& run) const {
    (void)run;
    return {};
  }
  // The placeholders captionValues() fills, so a recipe naming another is refused early.
  virtual std::vector<std::string> placeholders() const { return {}; }
};

// What a kind's parser is given: the recipe's YamlAccess, the file stem its files get
// ("fig3-a"), and its settings, the recipe's `defaults` overlaid by the panel's own keys
// (name, kind, caption and run removed). Each value keeps its node, so errors point at it.
struct PanelSource {
  const YamlAccess& yaml;
  std::string stem;
  std::vector<std::pair<std::string, YAML::Node>> settings;
  YAML::Node node;  // the panel's own mapping, for errors about it as a whole

  // The setting `key`, or nullptr.
  const YAML::Node* get(const std::string& key) const;
  // Refuses any setting not in `allowed`, naming the panel and the keys it takes.
  void checkKeys(const std::vector<std::string>& allowed, const std::string& kind) const;
};

using PanelParser = std::unique_ptr<Panel> (*)(const PanelSource& source);

// The kinds, `slice` first (the default).
const std::vector<std::pair<std::string, PanelParser>>& panelKinds();
// The parser of `kind`, or an InputError at `at` listing the kinds.
PanelParser panelParser(const YamlAccess& yaml, const YAML::Node& at, const std::string& kind);

}  // namespace fdit::viz::gallery
