#include "fdit/viz/gallery/render3d_panel.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "fdit/common/usage_error.h"
#include "fdit/viz/arm3d/camera.h"
#include "fdit/viz/arm3d/query_view.h"
#include "fdit/viz/arm3d/trace_configurations.h"
#include "fdit/viz/gl/view_size.h"
#include "fdit/viz/render/option_text.h"
#include "fdit/viz/replay/query_pick.h"
#include "fdit/viz/replay/trace_frames.h"

namespace fdit::viz::gallery {
namespace {

const std::vector<std::string> kSettings = {
    "config", "sample",      "along",  "solution", "camera",    "frame",
    "size",   "supersample", "ghosts", "grid",     "highlight", "world",
    "query",  "pick",        "step",   "row",      "steps",     "samples"};

std::string format(const char* pattern, double v) {
  char text[48];
  std::snprintf(text, sizeof text, pattern, v);
  return text;
}

// What a panel asks render3d for: `options` go on its command line; config, sample and
// solution say what the caption's values are read from.
struct Render3dSettings {
  std::string config = "start";
  trace::SampleId sample = 0;
  std::size_t solution = 0;  // 0: the last
  // A query step (render3d --query / --pick): its number or rule, and the step drawn.
  std::optional<std::uint64_t> query;
  std::string pick;
  std::optional<std::size_t> step;
  bool queryMode() const { return query.has_value() || !pick.empty(); }
  std::vector<std::string> options;  // render3d's, after the trace, before --out
};

class Render3dPanel final : public Panel {
 public:
  Render3dPanel(std::string stem, Render3dSettings settings)
      : stem_(std::move(stem)), s_(std::move(settings)) {}

  std::vector<std::vector<std::string>> commands(const RunFiles& run, const std::string& dir,
                                                 const FigureScale&) const override {
    std::vector<std::string> args = {"render3d", run.trace};
    args.insert(args.end(), s_.options.begin(), s_.options.end());
    args.insert(args.end(), {"--out", files(dir)[0]});
    return {args};
  }

  std::vector<std::string> files(const std::string& dir) const override {
    return {(std::filesystem::path(dir) / (stem_ + ".png")).string()};
  }

  std::vector<std::string> placeholders() const override {
    std::vector<std::string> names = {"seed",          "planner",        "samples",  "invalid",
                                      "batches",       "solutions",      "solution", "cost",
                                      "solution_time", "solution_batch", "waypoints"};
    if (s_.config == "sample") names.insert(names.end(), {"sample", "sample_batch", "valid"});
    if (s_.queryMode()) {
      names.insert(names.end(), {"query", "vertex", "query_batch", "k", "query_steps", "chosen",
                                 "ball_phi", "chosen_phi"});
    }
    return names;
  }

  std::map<std::string, std::string> captionValues(const RunFiles& run) const override {
    const TraceConfigurations t(run.trace);
    std::map<std::string, std::string> v = {{"seed", std::to_string(t.header().seed)},
                                            {"planner", t.header().planner},
                                            {"samples", std::to_string(t.sampleCount())},
                                            {"invalid", std::to_string(t.invalidCount())},
                                            {"batches", std::to_string(t.header().batch_limit)},
                                            {"solutions", std::to_string(t.solutionCount())}};
    for (const char* key : {"solution", "cost", "solution_time", "solution_batch", "waypoints"}) {
      v[key] = "none";
    }
    if (t.solutionCount() > 0) {
      const TraceSolution s = t.solution(s_.solution);
      v["solution"] = std::to_string(s.number);
      v["cost"] = format("%.4g", s.cost);
      v["solution_time"] = format("%.3g s", s.wall_time);
      v["solution_batch"] = std::to_string(s.batch);
      v["waypoints"] = std::to_string(s.path.size());
    }
    if (s_.queryMode()) queryValues(run.trace, v);
    if (s_.config == "sample") {
      const TraceSample s = t.sample(s_.sample);
      v["sample"] = std::to_string(s.id);
      v["sample_batch"] = std::to_string(s.batch);
      v["valid"] = s.valid ? "valid" : "invalid";
    }
    return v;
  }

 private:
  // The query the panel draws, found as render3d finds it.
  void queryValues(const std::string& trace, std::map<std::string, std::string>& v) const {
    TraceFrames frames(trace);
    std::uint64_t n = s_.query.value_or(0);
    if (!s_.pick.empty()) {
      const auto picked = pickQuery(frames.trace(), parsePickRule(s_.pick));
      if (!picked) throw UsageError("no query of " + trace + " qualifies for --pick " + s_.pick);
      n = *picked;
    }
    const trace::QueryEvent q = frames.query(n);
    v["query"] = std::to_string(q.query);
    v["vertex"] = std::to_string(q.vertex);
    v["query_batch"] = std::to_string(q.batch);
    v["k"] = std::to_string(q.k);
    v["query_steps"] = std::to_string(q.steps.size());
    v["chosen"] = std::to_string(q.chosen_step);
    v["ball_phi"] = format("%.2f", q.steps.front().phi);
    v["chosen_phi"] = format("%.2f", q.steps[q.chosen_step].phi);
  }

  std::string stem_;
  Render3dSettings s_;
};

long boundedInteger(const YamlAccess& y, const YAML::Node& node, const std::string& what, long lo,
                    long hi) {
  const long v = y.integer(node, what);
  if (v < lo || v > hi) {
    y.fail(node, "expected " + what + " from " + std::to_string(lo) + " to " + std::to_string(hi));
  }
  return v;
}

}  // namespace

std::unique_ptr<Panel> parseRender3dPanel(const PanelSource& p) {
  p.checkKeys(kSettings, "render3d");
  const YamlAccess& y = p.yaml;
  Render3dSettings s;
  std::string& config = s.config;
  std::vector<std::string>& options = s.options;
  if (const YAML::Node* n = p.get("query")) {
    s.query = static_cast<std::uint64_t>(boundedInteger(y, *n, "query", 0, 1L << 62));
    options.insert(options.end(), {"--query", std::to_string(*s.query)});
  }
  if (const YAML::Node* n = p.get("pick")) {
    if (s.query) y.fail(*n, "give query or pick, not both");
    s.pick = y.text(*n, "pick");
    try {
      parsePickRule(s.pick);
    } catch (const std::invalid_argument&) {
      y.fail(*n, "expected pick " + pickRuleNames());
    }
    options.insert(options.end(), {"--pick", s.pick});
  }
  const bool query = s.queryMode();
  for (const char* key : {"step", "row", "steps", "samples"}) {
    if (const YAML::Node* n = p.get(key); n && !query) {
      y.fail(*n, std::string(key) + " is for a query panel (query: N or pick: RULE)");
    }
  }
  if (const YAML::Node* n = p.get("step")) {
    s.step = static_cast<std::size_t>(boundedInteger(y, *n, "step", 0, 1000000));
    options.insert(options.end(), {"--step", std::to_string(*s.step)});
  }
  if (const YAML::Node* n = p.get("row")) {
    if (y.boolean(*n, "row")) options.push_back("--row");
  }
  if (const YAML::Node* n = p.get("steps")) {
    options.insert(options.end(), {"--steps", y.text(*n, "steps")});
  }
  if (const YAML::Node* n = p.get("samples")) {
    if (!y.boolean(*n, "samples")) options.push_back("--no-samples");
  }
  if (const YAML::Node* n = p.get("config")) {
    if (query) y.fail(*n, "config is for a configuration panel, not a query's");
    config = y.text(*n, "config");
    if (config != "start" && config != "goal" && config != "transition" && config != "path" &&
        config != "sample") {
      y.fail(*n, "expected config start, goal, transition, path or sample, got '" + config + "'");
    }
  }
  if (!query) options.insert(options.end(), {"--config", config});
  const YAML::Node* sample_node = p.get("sample");
  if (config == "sample") {
    if (!sample_node) y.fail(p.node, "panel " + p.stem + " has config: sample but no sample: ID");
    s.sample = static_cast<trace::SampleId>(
        boundedInteger(y, *sample_node, "sample", 0, static_cast<long>(trace::kNoSample) - 1));
    options.push_back(std::to_string(s.sample));
  } else if (sample_node) {
    y.fail(*sample_node, "sample is for config: sample");
  }
  if (const YAML::Node* n = p.get("along")) {
    if (config != "transition") y.fail(*n, "along is for config: transition");
    const double along = y.number(*n, "along");
    if (!(along >= 0 && along <= 1)) {
      y.fail(*n, "expected along from 0 (the start) to 1 (the goal)");
    }
    options.insert(options.end(), {"--along", formatNumber(along)});
  }
  if (const YAML::Node* n = p.get("solution")) {
    if (config != "transition" && config != "path") {
      y.fail(*n, "solution is for config: transition or path");
    }
    s.solution = static_cast<std::size_t>(boundedInteger(y, *n, "solution", 1, 1000000));
    options.insert(options.end(), {"--solution", std::to_string(s.solution)});
  }
  if (const YAML::Node* n = p.get("camera")) {
    const std::string camera = y.text(*n, "camera");
    try {
      const Eigen::AlignedBox3d unit(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
      cameraFromSpec(camera, unit, 1.0);
    } catch (const UsageError& e) {
      y.fail(*n, std::string("camera: ") + e.what());
    }
    options.insert(options.end(), {"--camera", camera});
  }
  if (const YAML::Node* n = p.get("frame")) {
    const std::string frame = y.text(*n, "frame");
    if (frame != "scene" && frame != "robot" && frame != "slot" && !(query && frame == "query")) {
      y.fail(*n, query ? "expected frame query, scene or robot"
                       : "expected frame scene, robot or slot");
    }
    options.insert(options.end(), {"--frame", frame});
  }
  if (const YAML::Node* n = p.get("size")) {
    const std::string size = y.text(*n, "size");
    try {
      parseViewSize(size);
    } catch (const std::invalid_argument& e) {
      y.fail(*n, std::string("size: ") + e.what());
    }
    options.insert(options.end(), {"--size", size});
  }
  if (const YAML::Node* n = p.get("supersample")) {
    options.insert(options.end(),
                   {"--supersample", std::to_string(boundedInteger(y, *n, "supersample", 1, 8))});
  }
  if (const YAML::Node* n = p.get("ghosts")) {
    if (query) {
      const std::string ghosts = y.text(*n, "ghosts");
      try {
        parseChargeGhosts(ghosts);
      } catch (const std::invalid_argument& e) {
        y.fail(*n, std::string("ghosts: ") + e.what());
      }
      options.insert(options.end(), {"--ghosts", ghosts});
    } else {
      if (config != "path") y.fail(*n, "ghosts is for config: path (or a query panel)");
      options.insert(options.end(),
                     {"--ghosts", std::to_string(boundedInteger(y, *n, "ghosts", 2, 200))});
    }
  }
  for (const auto& [key, flag] :
       {std::pair<const char*, const char*>{"highlight", "--no-highlight"},
        {"grid", "--no-grid"},
        {"world", "--no-world"}}) {
    if (const YAML::Node* n = p.get(key)) {
      if (!y.boolean(*n, key)) options.push_back(flag);
    }
  }
  return std::make_unique<Render3dPanel>(p.stem, std::move(s));
}

}  // namespace fdit::viz::gallery
