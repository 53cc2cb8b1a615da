#include "fdit/scene/scene_file.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "fdit/common/content_hash.h"
#include "fdit/common/limits.h"
#include "fdit/common/value_text.h"
#include "fdit/common/yaml_access.h"
#include "fdit/robot/robot_checker.h"
#include "fdit/scene/generators.h"
#include "fdit/scene/robot_section.h"
#include "fdit/scene/scene_checkers.h"
#include "fdit/scene/scene_yaml_parts.h"

namespace fdit::scene {
namespace {

// Unit-cube generators insist on the unit cube, so their fixed geometry means what it says.
void requireUnitCube(const YamlAccess& y, const YAML::Node& at, const Scene& s, const char* type) {
  for (std::size_t a = 0; a < s.dimension; ++a) {
    if (s.lower[a] != 0.0 || s.upper[a] != 1.0) {
      y.fail(at, std::string("generator '") + type + "' needs bounds [0, 1] on every axis");
    }
  }
}

class SceneParser {
 public:
  SceneParser(const std::string& label, const SceneLoadOptions& options)
      : y_(label), options_(options) {}

  Scene parse(const std::string& text) {
    const YAML::Node root = y_.parse(text);
    if (!root || root.IsNull()) throw InputError({y_.file(), 0, 0}, "the scene file is empty");
    if (!root.IsMap()) {
      // Not echoed: a file named by mistake (a trace, /etc/passwd) is not printed back.
      throw InputError(y_.at(root),
                       std::string("expected a scene: a mapping of keys (dimension, bounds, ...), "
                                   "got ") +
                           (root.IsSequence() ? "a list" : "plain text") +
                           "; is this a scene file?");
    }
    y_.checkKeys(root,
                 {"name", "description", "dimension", "bounds", "start", "goal", "resolution",
                  "motion_check", "time_limit", "obstacles", "generators", "robot"},
                 "the scene");
    Scene s;
    if (root["name"]) s.name = y_.text(root["name"], "name");
    if (root["description"]) s.description = y_.text(root["description"], "description");
    const YAML::Node dim = y_.require(root, "dimension", "the scene");
    const std::int64_t n = y_.integer(dim, "dimension");
    if (n < 1 || n > static_cast<std::int64_t>(kMaxDimension)) {
      y_.fail(dim, "expected a dimension from 1 to " + std::to_string(kMaxDimension) +
                       " (the planners' nearest-neighbour index holds at most " +
                       std::to_string(kMaxDimension) + " coordinates)");
    }
    s.dimension = static_cast<std::size_t>(n);
    // A robot scene may leave out bounds: they default to its joint limits.
    if (root["bounds"] || !root["robot"]) parseBounds(y_.require(root, "bounds", "the scene"), s);
    if (root["resolution"]) s.resolution = y_.positive(root["resolution"], "resolution");
    if (root["motion_check"]) {
      const std::string m = y_.text(root["motion_check"], "motion_check");
      if (m == "exact") {
        s.motion_check = MotionCheck::kExact;
      } else if (m == "discrete") {
        s.motion_check = MotionCheck::kDiscrete;
      } else {
        y_.fail(root["motion_check"],
                "expected motion_check to be exact or discrete, got '" + m + "'");
      }
    }
    if (root["time_limit"]) {
      s.time_limit = y_.positive(root["time_limit"], "time_limit");
      if (s.time_limit > kMaxTimeLimit) {
        y_.fail(root["time_limit"], "expected a time_limit of at most " +
                                        std::to_string(static_cast<long>(kMaxTimeLimit)) +
                                        " s (a deadline beyond it overflows the clock)");
      }
    }
    if (root["robot"]) readRobotSection(y_, root, s);
    if (root["obstacles"]) parseObstacles(root["obstacles"], s);
    if (root["generators"]) parseGenerators(root["generators"], root, s);
    if (s.obstacles.size() > limitValue(Limit::kSceneBoxes)) {
      throw InputError({y_.file(), 0, 0}, "the scene has " + std::to_string(s.obstacles.size()) +
                                              " obstacle boxes, above " +
                                              describeLimit(Limit::kSceneBoxes));
    }
    checkScale(root, s);
    if (options_.instance != 0 && s.instance_count == 0) {
      throw InputError({y_.file(), 0, 0}, "--instance " + std::to_string(options_.instance) +
                                              " given, but this scene has no instances");
    }
    checkStates(root, s);
    return s;
  }

 private:
  void parseBounds(const YAML::Node& node, Scene& s) {
    const std::size_t n = s.dimension;
    if (node.IsSequence()) {
      const auto lohi = y_.numbers(node, 2, "bounds (a [lower, upper] pair for every axis)");
      s.lower.assign(n, lohi[0]);
      s.upper.assign(n, lohi[1]);
    } else if (node.IsMap()) {
      y_.checkKeys(node, {"lower", "upper"}, "bounds");
      s.lower = y_.numbers(y_.require(node, "lower", "bounds"), n, "bounds.lower");
      s.upper = y_.numbers(y_.require(node, "upper", "bounds"), n, "bounds.upper");
    } else {
      y_.fail(node, "expected bounds as [lower, upper] or {lower: [...], upper: [...]}");
    }
    for (std::size_t a = 0; a < n; ++a) {
      if (!(s.lower[a] < s.upper[a])) {
        y_.fail(node,
                "bounds of axis " + std::to_string(a) + " are empty: lower must be below upper");
      }
    }
  }

  // What OMPL and the planners can work with: OMPL's motion resolution is resolution / diagonal
  // and must lie in (0, 1); one discrete motion check tests up to diagonal / resolution states;
  // the neighbourhood radius r(q) needs the bounds' volume as a double.
  void checkScale(const YAML::Node& root, const Scene& s) const {
    double diagonal2 = 0, volume = 1;
    for (std::size_t a = 0; a < s.dimension; ++a) {
      const double extent = s.upper[a] - s.lower[a];
      diagonal2 += extent * extent;
      volume *= extent;
    }
    const double diagonal = std::sqrt(diagonal2);
    const YAML::Node where = root["bounds"] ? root["bounds"] : root["robot"];
    if (!std::isfinite(diagonal) || !std::isnormal(volume)) {
      y_.fail(where,
              "the bounds' volume (the product of the extents) is beyond what a double "
              "holds; the planners' neighbourhood radius needs it: rescale the problem");
    }
    const YAML::Node res = root["resolution"] ? root["resolution"] : where;
    const double states = diagonal / s.resolution;
    std::ostringstream m;
    m << std::setprecision(6) << "resolution " << s.resolution;
    if (!(states > 1)) {
      m << " is not below the bounds' diagonal " << diagonal
        << ": a motion would be checked at its ends only";
      y_.fail(res, m.str());
    }
    if (states > kMaxMotionStates) {
      m << " is too fine: checking a motion along the bounds' diagonal (" << diagonal
        << ") would test " << std::setprecision(3) << states << " states, above the limit of "
        << static_cast<long>(kMaxMotionStates)
        << " that keeps one motion check bounded; use a resolution of at least "
        << std::setprecision(6) << diagonal / kMaxMotionStates;
      y_.fail(res, m.str());
    }
  }

  void parseObstacles(const YAML::Node& list, Scene& s) {
    if (!list.IsSequence()) y_.fail(list, "expected obstacles to be a list of boxes");
    if (list.size() > limitValue(Limit::kSceneBoxes)) {
      y_.fail(list, "the scene lists " + std::to_string(list.size()) + " obstacles, above " +
                        describeLimit(Limit::kSceneBoxes));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node b = list[i];
      const std::string what = "obstacle " + std::to_string(i + 1);
      y_.requireMap(b, what);
      y_.checkKeys(b, {"lower", "upper", "span", "label"}, what);
      validity::Box box;
      box.label = b["label"] ? y_.text(b["label"], what + " label") : what;
      if (b["span"]) {
        if (b["lower"] || b["upper"])
          y_.fail(b, what + ": give either span or lower/upper, not both");
        parseSpan(b["span"], what, s, box);
      } else {
        box.lower = y_.numbers(y_.require(b, "lower", what), s.dimension, what + " lower");
        box.upper = y_.numbers(y_.require(b, "upper", what), s.dimension, what + " upper");
      }
      for (std::size_t a = 0; a < s.dimension; ++a) {
        if (box.upper[a] < box.lower[a]) {
          y_.fail(b, what + " has a negative width along axis " + std::to_string(a) +
                         " (upper below lower)");
        }
      }
      s.obstacles.push_back(std::move(box));
    }
  }

  // span: {axis: [lo, hi], ...}; unnamed axes span the bounds, which keeps R^16 walls short.
  void parseSpan(const YAML::Node& span, const std::string& what, const Scene& s,
                 validity::Box& box) {
    y_.requireMap(span, what + " span");
    box.lower = s.lower;
    box.upper = s.upper;
    for (const auto& kv : span) {
      const std::int64_t axis = y_.integer(kv.first, what + " span axis");
      if (axis < 0 || axis >= static_cast<std::int64_t>(s.dimension)) {
        y_.fail(kv.first, what + ": axis " + std::to_string(axis) + " is outside 0.." +
                              std::to_string(s.dimension - 1));
      }
      const auto lohi = y_.numbers(kv.second, 2, what + " span of axis " + std::to_string(axis));
      box.lower[static_cast<std::size_t>(axis)] = lohi[0];
      box.upper[static_cast<std::size_t>(axis)] = lohi[1];
    }
  }

  void parseGenerators(const YAML::Node& list, const YAML::Node& root, Scene& s) {
    if (!list.IsSequence()) y_.fail(list, "expected generators to be a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node g = list[i];
      const std::string what = "generator " + std::to_string(i + 1);
      y_.requireMap(g, what);
      const std::string type = y_.text(y_.require(g, "type", what), what + " type");
      if (type == "dividing_walls") {
        y_.checkKeys(g, {"type"}, what);
        requireUnitCube(y_, g, s, "dividing_walls");
        if (s.dimension < 2) y_.fail(g, "dividing_walls needs at least 2 dimensions");
        append(s, dividingWalls(s.dimension));
      } else if (type == "random_rectangles") {
        parseRandomRectangles(g, root, what, s);
      } else if (type == "corridor") {
        y_.checkKeys(g, {"type", "wall", "corridor_centre", "corridor_width"}, what);
        requireUnitCube(y_, g, s, "corridor");
        if (s.dimension != 2)
          y_.fail(g, "corridor is a 2D generator; the scene has dimension " +
                         std::to_string(s.dimension));
        CorridorParams p;
        if (g["wall"]) {
          const auto w = y_.numbers(g["wall"], 2, "corridor wall extent [lower, upper]");
          p.wall_lower = w[0];
          p.wall_upper = w[1];
          if (!(w[0] < w[1])) y_.fail(g["wall"], "corridor wall extent must be increasing");
        }
        if (g["corridor_centre"])
          p.corridor_centre = y_.number(g["corridor_centre"], "corridor_centre");
        if (g["corridor_width"])
          p.corridor_width = y_.positive(g["corridor_width"], "corridor_width");
        append(s, corridorWalls(p));
      } else {
        y_.fail(g["type"], "unknown generator type '" + type +
                               "'; expected dividing_walls, random_rectangles or corridor");
      }
    }
  }

  void parseRandomRectangles(const YAML::Node& g, const YAML::Node& root, const std::string& what,
                             Scene& s) {
    y_.checkKeys(g, {"type", "count", "side", "seed", "instances"}, what);
    requireUnitCube(y_, g, s, "random_rectangles");
    if (s.dimension < 2) y_.fail(g, "random_rectangles needs at least 2 dimensions");
    RandomRectanglesParams p;
    p.dimension = s.dimension;
    if (g["count"]) {
      // Checked before it is narrowed, so 2^32 + 5 is not 5; at most the scene's box limit.
      const std::int64_t count = y_.integer(g["count"], "count");
      const auto max_boxes = limitValue(Limit::kSceneBoxes);
      if (count < 0 || static_cast<std::uint64_t>(count) > max_boxes) {
        y_.fail(g["count"], "expected a count from 0 to " + std::to_string(max_boxes) + ", " +
                                describeLimit(Limit::kSceneBoxes));
      }
      p.count = static_cast<int>(count);
    }
    if (g["side"]) {
      const auto side = y_.numbers(g["side"], 2, "side [min, max]");
      // Sides are lengths in the unit square the boxes are placed in.
      if (!(side[0] > 0 && side[0] <= side[1] && side[1] <= 1))
        y_.fail(g["side"], "expected 0 < min side <= max side <= 1");
      p.min_side = side[0];
      p.max_side = side[1];
    }
    std::int64_t base_seed = 1;
    if (g["seed"]) {
      base_seed = y_.integer(g["seed"], "seed");
      if (base_seed < 0 || base_seed > 4294967295LL) {
        y_.fail(g["seed"], "expected a seed from 0 to 4294967295");
      }
    }
    int instances = 1;
    if (g["instances"]) {
      const std::int64_t n = y_.integer(g["instances"], "instances");
      if (n < 1 || n > 1000000) y_.fail(g["instances"], "expected 1 to 1000000 instances");
      instances = static_cast<int>(n);
    }
    if (s.instance_count != 0) y_.fail(g, "a scene can have only one instanced generator");
    s.instance_count = instances;
    s.instance = options_.instance == 0 ? 1 : options_.instance;
    if (s.instance < 1 || s.instance > instances) {
      throw InputError(y_.at(g), "--instance " + std::to_string(s.instance) +
                                     " is outside this scene's instances 1.." +
                                     std::to_string(instances));
    }
    // Instance i uses seed base_seed + i - 1: the default base 1 gives seeds 1..instances.
    p.seed = static_cast<std::uint64_t>(base_seed + s.instance - 1);
    // Boxes must avoid start and goal, so those are read first.
    const auto start = readState(y_.require(root, "start", "the scene"), s, "start");
    const auto goal = readGoal(y_.require(root, "goal", "the scene"), s).first;
    try {
      append(s, randomRectangles(p, start, goal));
    } catch (const std::runtime_error& e) {
      y_.fail(g, e.what());
    }
  }

  static void append(Scene& s, std::vector<validity::Box> boxes) {
    for (auto& b : boxes) s.obstacles.push_back(std::move(b));
  }

  std::vector<double> readState(const YAML::Node& node, const Scene& s, const std::string& what) {
    return y_.numbers(node, s.dimension, what);
  }

  std::pair<std::vector<double>, double> readGoal(const YAML::Node& node, const Scene& s) {
    y_.requireMap(node, "goal ({state: [...], tolerance: t})");
    y_.checkKeys(node, {"state", "tolerance"}, "goal");
    auto state = readState(y_.require(node, "state", "goal"), s, "goal state");
    const double tol =
        node["tolerance"] ? y_.positive(node["tolerance"], "goal tolerance") : s.goal_tolerance;
    return {state, tol};
  }

  void checkStates(const YAML::Node& root, Scene& s) {
    const YAML::Node start = y_.require(root, "start", "the scene");
    const YAML::Node goal = y_.require(root, "goal", "the scene");
    s.start = readState(start, s, "start");
    std::tie(s.goal, s.goal_tolerance) = readGoal(goal, s);
    const auto checker = makeStateChecker(s);
    auto check = [&](const YAML::Node& at, const std::vector<double>& q, const char* what) {
      for (std::size_t a = 0; a < s.dimension; ++a) {
        if (q[a] < s.lower[a] || q[a] > s.upper[a]) {
          y_.fail(at, std::string(what) + " " + pointText(q) +
                          " is outside the bounds along axis " + std::to_string(a));
        }
      }
      if (!checker->isValid(q.data())) {
        y_.fail(at, std::string(what) + " " + pointText(q) + " is in collision" +
                        robot::describeContacts(*checker, q.data()));
      }
    };
    check(start, s.start, "start");
    check(goal["state"], s.goal, "goal");
  }

  YamlAccess y_;
  SceneLoadOptions options_;
};

}  // namespace

Scene loadSceneText(const std::string& text, const std::string& file_label,
                    const SceneLoadOptions& options) {
  Scene s = SceneParser(file_label, options).parse(text);
  s.source_path = file_label;
  s.source_hash = contentHash(text);
  return s;
}

Scene loadSceneFile(const std::string& path, const SceneLoadOptions& options) {
  Scene s = loadSceneText(readBoundedFile(path, "the scene file"), path, options);
  s.files.insert(s.files.begin(), path);
  return s;
}

std::string sceneToYaml(const Scene& s) {
  // Three maps in a row (scene_yaml_parts.h): the obstacles between them are written by hand
  // when they can be, since emitting their doubles was most of the cost.
  std::string text = emittedMap([&](YAML::Emitter& out) { writeSceneHead(out, s); });
  if (!s.obstacles.empty()) {
    text += '\n';
    if (!appendPlainObstaclesYaml(s.obstacles, text)) text += emittedObstaclesYaml(s.obstacles);
  }
  if (s.robot) {
    text += '\n';
    text += emittedMap([&](YAML::Emitter& out) { writeRobotSection(out, *s.robot); });
  }
  return text + "\n";
}

}  // namespace fdit::scene
