#include "fdit/viz/gallery/panel.h"
#include "fdit/viz/gallery/render3d_panel.h"
#include "fdit/viz/gallery/slice_panel.h"

namespace fdit::viz::gallery {

const std::vector<std::pair<std::string, PanelParser>>& panelKinds() {
  // One row per kind; a new kind adds its row here.
  static const std::vector<std::pair<std::string, PanelParser>> kinds = {
      {"slice", parseSlicePanel},
      {"render3d", parseRender3dPanel},
  };
  return kinds;
}

PanelParser panelParser(const YamlAccess& yaml, const YAML::Node& at, const std::string& kind) {
  std::string names;
  for (const auto& [name, parser] : panelKinds()) {
    if (name == kind) return parser;
    names += (names.empty() ? "" : ", ") + name;
  }
  yaml.fail(at, "unknown panel kind '" + kind + "'; the kinds are " + names);
}

const YAML::Node* PanelSource::get(const std::string& key) const {
  for (const auto& [name, value] : settings) {
    if (name == key) return &value;
  }
  return nullptr;
}

void PanelSource::checkKeys(const std::vector<std::string>& allowed,
                            const std::string& kind) const {
  for (const auto& [name, value] : settings) {
    bool known = false;
    for (const std::string& a : allowed) known = known || a == name;
    if (known) continue;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    yaml.fail(value, "unknown setting '" + name + "' for a " + kind + " panel (" + stem +
                         "); it takes name, kind, caption, run and: " + list);
  }
}

}  // namespace fdit::viz::gallery
