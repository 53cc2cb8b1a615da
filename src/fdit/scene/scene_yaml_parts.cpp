#include "fdit/scene/scene_yaml_parts.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace fdit::scene {
namespace {

// Labels the emitter is known to write as they are: a letter first, then letters, digits,
// single inner spaces, '_', '-' or '.'; none of the words YAML reads as null or a boolean
// (the emitter may quote those). Anything else goes the emitter's way.
bool isPlainLabel(const std::string& label) {
  if (label.empty() || !std::isalpha(static_cast<unsigned char>(label.front())) ||
      label.back() == ' ') {
    return false;
  }
  for (std::size_t i = 0; i < label.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(label[i]);
    const bool allowed =
        std::isalnum(c) || c == '_' || c == '-' || c == '.' || (c == ' ' && label[i - 1] != ' ');
    if (!allowed || c >= 0x80) return false;
  }
  std::string lower(label);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (std::string_view word :
       {"null", "y", "n", "yes", "no", "true", "false", "on", "off", "nan", "inf"}) {
    if (lower == word) return false;
  }
  return true;
}

// As a stream at precision 17 writes it (printf's %.17g), which is what the emitter's
// SetDoublePrecision(17) gives for a finite double.
void appendDouble(double x, std::string& out) {
  char text[32];
#if __cpp_lib_to_chars >= 201611L
  const auto r = std::to_chars(text, text + sizeof text, x, std::chars_format::general, 17);
  out.append(text, r.ptr);
#else  // the browser build's C++ library has no floating-point to_chars
  out.append(text, static_cast<std::size_t>(std::snprintf(text, sizeof text, "%.17g", x)));
#endif
}

void appendFlowList(const std::vector<double>& values, std::string& out) {
  out += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ", ";
    appendDouble(values[i], out);
  }
  out += ']';
}

}  // namespace

bool appendPlainObstaclesYaml(const std::vector<validity::Box>& obstacles, std::string& out) {
  for (const validity::Box& b : obstacles) {
    if (!isPlainLabel(b.label) || b.lower.empty() || b.upper.empty()) return false;
    for (const auto* side : {&b.lower, &b.upper}) {
      for (const double x : *side) {
        if (!std::isfinite(x)) return false;  // the emitter writes .inf / .nan
      }
    }
  }
  out += "obstacles:";
  for (const validity::Box& b : obstacles) {
    out += "\n  - {label: ";
    out += b.label;
    out += ", lower: ";
    appendFlowList(b.lower, out);
    out += ", upper: ";
    appendFlowList(b.upper, out);
    out += '}';
  }
  return true;
}

void writeSceneHead(YAML::Emitter& out, const Scene& s) {
  if (!s.name.empty()) out << YAML::Key << "name" << YAML::Value << s.name;
  if (!s.description.empty()) out << YAML::Key << "description" << YAML::Value << s.description;
  out << YAML::Key << "dimension" << YAML::Value << s.dimension;
  out << YAML::Key << "bounds" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "lower" << YAML::Value << YAML::Flow << s.lower;
  out << YAML::Key << "upper" << YAML::Value << YAML::Flow << s.upper;
  out << YAML::EndMap;
  out << YAML::Key << "start" << YAML::Value << YAML::Flow << s.start;
  out << YAML::Key << "goal" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "state" << YAML::Value << YAML::Flow << s.goal;
  out << YAML::Key << "tolerance" << YAML::Value << s.goal_tolerance;
  out << YAML::EndMap;
  out << YAML::Key << "resolution" << YAML::Value << s.resolution;
  out << YAML::Key << "motion_check" << YAML::Value
      << (s.motion_check == MotionCheck::kExact ? "exact" : "discrete");
  out << YAML::Key << "time_limit" << YAML::Value << s.time_limit;
}

void writeObstaclesEntry(YAML::Emitter& out, const std::vector<validity::Box>& obstacles) {
  out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const validity::Box& b : obstacles) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "label" << YAML::Value << b.label;
    out << YAML::Key << "lower" << YAML::Value << YAML::Flow << b.lower;
    out << YAML::Key << "upper" << YAML::Value << YAML::Flow << b.upper;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

std::string emittedMap(const std::function<void(YAML::Emitter&)>& write_entries) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  write_entries(out);
  out << YAML::EndMap;
  return out.c_str();
}

std::string emittedObstaclesYaml(const std::vector<validity::Box>& obstacles) {
  return emittedMap([&](YAML::Emitter& out) { writeObstaclesEntry(out, obstacles); });
}

}  // namespace fdit::scene
