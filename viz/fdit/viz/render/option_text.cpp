#include "fdit/viz/render/option_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "fdit/common/number_chars.h"
#include "fdit/common/value_text.h"

namespace fdit::viz {
namespace {

struct LayerName {
  const char* name;
  bool Layers::*field;
};
constexpr LayerName kLayers[] = {
    {"obstacles", &Layers::obstacles},
    {"valid", &Layers::valid_samples},
    {"invalid", &Layers::invalid_samples},
    {"tree", &Layers::tree},
    {"path", &Layers::path},
    {"informed", &Layers::informed_set},
    {"ellipse", &Layers::search_ellipse},
    {"charges", &Layers::charges},
    {"resultant", &Layers::resultant},
    {"start_goal", &Layers::start_goal},
    {"axes", &Layers::axes},
    {"legend", &Layers::legend},
    {"caption", &Layers::caption},
    {"bars", &Layers::dimension_bars},
    {"measures", &Layers::measures},
};

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

std::string trimmed(const std::string& s) {
  const auto from = s.find_first_not_of(" \t");
  if (from == std::string::npos) return "";
  return s.substr(from, s.find_last_not_of(" \t") - from + 1);
}

}  // namespace

bool Layers::*layerField(const std::string& name) {
  for (const LayerName& l : kLayers) {
    if (name == l.name) return l.field;
  }
  std::string all;
  for (const LayerName& l : kLayers) all += (all.empty() ? "" : ", ") + std::string(l.name);
  throw std::invalid_argument("unknown layer " + quotedInput(name) + "; the layers are " + all);
}

namespace {

double parseNumber(const std::string& text, const std::string& what) {
  const std::string t = trimmed(text);
  const std::optional<double> value = parseDouble(t);
  if (!value || !std::isfinite(*value)) {
    throw std::invalid_argument("expected a number for " + what + ", got " + quotedInput(text));
  }
  return *value;
}

std::size_t parseIndex(const std::string& text, const char* what = "an axis index") {
  const std::string t = trimmed(text);
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size()) {
    throw std::invalid_argument("expected " + std::string(what) + " (0, 1, ...), got " +
                                quotedInput(text));
  }
  return value;
}

}  // namespace

std::vector<std::string> layerNames() {
  std::vector<std::string> names;
  for (const LayerName& l : kLayers) names.emplace_back(l.name);
  return names;
}

Layers parseLayers(const std::string& text, const Layers& base) {
  const auto items = split(text, ',');
  if (items.empty()) throw std::invalid_argument("expected a list of layers, got nothing");
  std::size_t signed_items = 0;
  for (const std::string& raw : items) {
    const std::string item = trimmed(raw);
    if (item.empty()) throw std::invalid_argument("an empty layer name in " + quotedInput(text));
    if (item[0] == '+' || item[0] == '-') ++signed_items;
  }
  if (signed_items != 0 && signed_items != items.size()) {
    throw std::invalid_argument("layers " + quotedInput(text) +
                                " mix the two forms: either every name has a sign (+name "
                                "switches on, -name off) or none has (exactly those on)");
  }
  Layers layers = base;
  if (signed_items == 0) {
    for (const LayerName& l : kLayers) layers.*l.field = false;
  }
  for (const std::string& raw : items) {
    const std::string item = trimmed(raw);
    const bool on = item[0] != '-';
    const std::string name = signed_items ? item.substr(1) : item;
    layers.*layerField(name) = on;
  }
  return layers;
}

std::string formatLayers(const Layers& layers) {
  const Layers defaults;
  std::string text;
  for (const LayerName& l : kLayers) {
    if (layers.*l.field == defaults.*l.field) continue;
    text += (text.empty() ? "" : ",") + std::string(layers.*l.field ? "+" : "-") + l.name;
  }
  return text;
}

std::pair<std::size_t, std::size_t> parseAxes(const std::string& text) {
  const auto parts = split(text, ',');
  if (parts.size() != 2) {
    throw std::invalid_argument("expected two axis indices as 'i,j', got " + quotedInput(text));
  }
  const std::size_t i = parseIndex(parts[0]), j = parseIndex(parts[1]);
  if (i == j) throw std::invalid_argument("the two axes must differ, got " + quotedInput(text));
  return {i, j};
}

std::vector<std::size_t> parseSteps(const std::string& text) {
  std::vector<std::size_t> steps;
  for (const std::string& part : split(text, ',')) {
    const std::size_t s = parseIndex(part, "a step number");
    if (std::find(steps.begin(), steps.end(), s) != steps.end()) {
      throw std::invalid_argument("step " + std::to_string(s) + " is listed twice in " +
                                  quotedInput(text));
    }
    steps.push_back(s);
  }
  if (steps.empty()) throw std::invalid_argument("expected step numbers separated by commas");
  return steps;
}

std::string formatSteps(const std::vector<std::size_t>& steps) {
  std::string text;
  for (std::size_t s : steps) text += (text.empty() ? "" : ",") + std::to_string(s);
  return text;
}

PageSize parsePageSize(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) {
    throw std::invalid_argument("expected a size as WIDTHxHEIGHT in px (e.g. 1200x800), got " +
                                quotedInput(text));
  }
  PageSize page{parseNumber(text.substr(0, x), "the width"),
                parseNumber(text.substr(x + 1), "the height")};
  if (!(page.width >= 50) || !(page.height >= 50) || page.width > 20000 || page.height > 20000) {
    throw std::invalid_argument("the size must be 50 to 20000 px each way, got " +
                                quotedInput(text));
  }
  return page;
}

std::vector<double> parseNumbers(const std::string& text) {
  std::vector<double> values;
  for (const std::string& part : split(text, ',')) values.push_back(parseNumber(part, "a list"));
  if (values.empty()) throw std::invalid_argument("expected numbers separated by commas");
  return values;
}

PlaneBox parseWindow(const std::string& text) {
  const auto v = parseNumbers(text);
  if (v.size() != 4 || !(v[0] < v[2]) || !(v[1] < v[3])) {
    throw std::invalid_argument(
        "expected a window as 'x0,y0,x1,y1' with x0 < x1 and y0 < y1, got " + quotedInput(text));
  }
  return {{v[0], v[1]}, {v[2], v[3]}};
}

Zoom parseZoom(const std::string& text) {
  if (text == "bounds") return Zoom::kBounds;
  if (text == "query") return Zoom::kQuery;
  if (text == "steps") return Zoom::kSteps;
  throw std::invalid_argument("expected zoom bounds, query or steps, got " + quotedInput(text));
}

const char* zoomName(Zoom zoom) {
  switch (zoom) {
    case Zoom::kBounds:
      return "bounds";
    case Zoom::kQuery:
      return "query";
    case Zoom::kSteps:
      return "steps";
  }
  return "?";
}

ArrowScaling parseArrowScaling(const std::string& text) {
  if (text == "log") return ArrowScaling::kLogarithmic;
  if (text == "linear") return ArrowScaling::kNormalised;
  throw std::invalid_argument("expected arrows log or linear, got " + quotedInput(text));
}

const char* arrowScalingName(ArrowScaling scaling) {
  return scaling == ArrowScaling::kLogarithmic ? "log" : "linear";
}

OffSlab parseOffSlab(const std::string& text) {
  if (text == "fade") return OffSlab::kFade;
  if (text == "hide") return OffSlab::kHide;
  throw std::invalid_argument("expected off-slab fade or hide, got " + quotedInput(text));
}

const char* offSlabName(OffSlab off_slab) {
  return off_slab == OffSlab::kFade ? "fade" : "hide";
}

std::string formatNumber(double value) {
  char text[32];
  const char* end = std::isfinite(value) ? shortestChars(text, text + sizeof text, value) : nullptr;
  return end != nullptr ? std::string(text, static_cast<std::size_t>(end - text))
                        : std::to_string(value);
}

std::string formatNumbers(const std::vector<double>& values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : ",") + formatNumber(v);
  return text;
}

}  // namespace fdit::viz
