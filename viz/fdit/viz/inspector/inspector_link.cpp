#include "fdit/viz/inspector/inspector_link.h"

#include <cctype>
#include <limits>
#include <set>
#include <stdexcept>
#include <vector>

#include "fdit/common/usage_error.h"
#include "fdit/common/value_text.h"
#include "fdit/viz/render/option_text.h"

namespace fdit::viz {
namespace {

const char* const kKeys[] = {"query", "step", "batch", "pick", "dims", "layers", "zoom"};

std::vector<std::string> split(const std::string& text, char at) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  for (;;) {
    const std::size_t to = text.find(at, from);
    parts.push_back(text.substr(from, to - from));
    if (to == std::string::npos) return parts;
    from = to + 1;
  }
}

// %XX escapes, as a browser may write ',' or '+' in an address.
std::string unescaped(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size() &&
        std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
      out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::uint64_t count(const std::string& key, const std::string& value, std::uint64_t max) {
  try {
    return readCount("#" + key, value, 0, max);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

InspectOptions parseInspectorLink(const std::string& fragment) {
  InspectOptions o;
  const std::string text = !fragment.empty() && fragment[0] == '#' ? fragment.substr(1) : fragment;
  if (text.empty()) return o;
  std::set<std::string> seen;
  for (const std::string& part : split(text, '&')) {
    if (part.empty()) continue;
    const std::size_t eq = part.find('=');
    if (eq == std::string::npos) {
      throw UsageError("#" + shortenedInput(part) + ": expected key=value (query=10&step=3)");
    }
    const std::string key = unescaped(part.substr(0, eq));
    const std::string value = unescaped(part.substr(eq + 1));
    if (!seen.insert(key).second) throw UsageError("#" + shortenedInput(key) + " is given twice");
    if (key == "query") {
      o.query = count(key, value, std::numeric_limits<std::uint64_t>::max());
    } else if (key == "step") {
      o.step = count(key, value, std::numeric_limits<int>::max());
    } else if (key == "batch") {
      o.batch =
          static_cast<std::uint32_t>(count(key, value, std::numeric_limits<std::uint32_t>::max()));
    } else if (key == "pick") {
      o.pick = value;
    } else if (key == "dims") {
      o.dims = value;
    } else if (key == "layers") {
      o.layers = value;
    } else if (key == "zoom") {
      o.zoom = value;
    } else {
      std::string known;
      for (const char* k : kKeys) known += (known.empty() ? "" : ", ") + std::string(k);
      throw UsageError("#" + shortenedInput(key) + ": not a key of the inspector's links (" +
                       known + ")");
    }
  }
  return o;
}

std::string inspectorLink(const InspectorState& state) {
  std::vector<std::string> parts;
  const Moment& m = state.moment;
  if (m.kind == Moment::Kind::kQuery) {
    parts.push_back("query=" + std::to_string(m.query));
    parts.push_back("step=" + std::to_string(m.step));
  } else if (m.kind == Moment::Kind::kBatch) {
    parts.push_back("batch=" + std::to_string(m.batch));
  }
  if (state.dims) {
    parts.push_back("dims=" + std::to_string(state.dims->first) + "," +
                    std::to_string(state.dims->second));
  }
  if (!state.window && state.zoom != InspectorState{}.zoom) {
    parts.push_back(std::string("zoom=") + zoomName(state.zoom));
  }
  const Layers start = InspectorState::inspectorLayers();
  std::string layers;
  for (const std::string& name : layerNames()) {
    bool Layers::*field = layerField(name);
    if (state.layers.*field == start.*field) continue;
    layers += (layers.empty() ? "" : ",") + std::string(state.layers.*field ? "+" : "-") + name;
  }
  if (!layers.empty()) parts.push_back("layers=" + layers);
  std::string link;
  for (const std::string& p : parts) link += (link.empty() ? "" : "&") + p;
  return link;
}

}  // namespace fdit::viz
