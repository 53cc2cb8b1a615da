#include "fdit/viz/arm3d/arm_figure.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "fdit/scene/scene_checkers.h"

namespace fdit::viz {
namespace {

constexpr double kGhostAlpha = 0.25;
// A body's next ghost waits until it has moved this share of its size (ArmFigureSpec::ghosts).
constexpr double kGhostSpacing = 0.5;
constexpr double kGhostTint = 0.55;  // how much of the start-to-goal tint a ghost takes
constexpr double kTrailRadius = 0.006;
constexpr double kTrailStep = 0.05;  // joint-space length between trail points
const Rgba kCarriedDefault{0.55, 0.56, 0.58};
const Rgba kGround{0.90, 0.90, 0.88};
// The translucent carried box of a solid copy: a layer after every ghost's.
constexpr int kCarriedLayer = 1 << 20;

Shape shapeOf(robot::Primitive::Kind kind) {
  switch (kind) {
    case robot::Primitive::Kind::kBox:
      return Shape::kBox;
    case robot::Primitive::Kind::kCylinder:
      return Shape::kCylinder;
    case robot::Primitive::Kind::kSphere:
      return Shape::kSphere;
  }
  return Shape::kBox;
}

Rgba rgba(const robot::Rgb& c) {
  return {c[0], c[1], c[2]};
}

bool touches(const std::vector<robot::Contact>& contacts, robot::BodyId body) {
  return std::any_of(contacts.begin(), contacts.end(),
                     [&](const robot::Contact& c) { return c.a == body || c.b == body; });
}

double distance(const Configuration& a, const Configuration& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d);
}

Configuration lerp(const Configuration& a, const Configuration& b, double t) {
  Configuration q(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) q[i] = a[i] + t * (b[i] - a[i]);
  return q;
}

// The exact axis-aligned box around a placed primitive.
Eigen::AlignedBox3d worldBox(const robot::Primitive& p, const Eigen::Isometry3d& at) {
  const Eigen::Isometry3d pose = at * p.origin;
  const Eigen::Matrix3d r = pose.linear();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (p.kind) {
    case robot::Primitive::Kind::kBox:
      half = r.cwiseAbs() * (0.5 * p.size);
      break;
    case robot::Primitive::Kind::kCylinder: {
      const Eigen::Vector3d axis = r.col(2);
      for (int i = 0; i < 3; ++i) {
        half[i] = p.size.x() * std::sqrt(std::max(0.0, 1 - axis[i] * axis[i])) +
                  0.5 * p.size.z() * std::abs(axis[i]);
      }
      break;
    }
    case robot::Primitive::Kind::kSphere:
      half = Eigen::Vector3d::Constant(p.size.x());
      break;
  }
  return {pose.translation() - half, pose.translation() + half};
}

class FigureBuilder {
 public:
  FigureBuilder(const scene::Scene& scene, const ArmFigureSpec& spec)
      : scene_(scene), spec_(spec), checker_(scene::makeRobotChecker(scene)), task_(*scene.robot) {}

  ArmFigure build() {
    for (const Configuration& q : spec_.solid) {
      check(q);
      if (spec_.highlight_collisions) {
        for (const robot::Contact& c : checker_.contacts(q.data())) figure_.contacts.push_back(c);
      }
    }
    for (const Configuration& q : spec_.path) check(q);
    if (task_.carried) {
      const robot::LinkPoses at_goal = checker_.linkPoses(scene_.goal.data());
      robot::Primitive box;
      box.size = task_.carried->size;
      figure_.slot_focus = worldBox(box, robot::carriedPose(task_, at_goal));
    }
    if (spec_.world) addWorld();
    if (spec_.ground_grid) addGround();
    const auto ghosts = evenlySpaced(spec_.path, spec_.ghosts);
    for (std::size_t g = 0; g < ghosts.size(); ++g) {
      // Tinted from the start's colour to the goal's, so the order along the path shows.
      const double t = ghosts.size() > 1 ? static_cast<double>(g) / (ghosts.size() - 1) : 0.0;
      const Rgba tint = mix(palette::kStart, palette::kGoal, t);
      addRobot(ghosts[g], kGhostAlpha, static_cast<int>(g) + 1, {}, &tint);
    }
    int layer = static_cast<int>(ghosts.size());
    for (const ArmFigureSpec::GhostRobot& g : spec_.ghost_robots) {
      check(g.q);
      std::vector<robot::Contact> contacts;
      if (g.contacts_red) contacts = checker_.contacts(g.q.data());
      addRobot(g.q, kGhostAlpha, ++layer, contacts, &g.tint, /*thin_out=*/false);
    }
    addTrail();
    for (const Configuration& q : spec_.solid) addRobot(q, 1.0, 0, figure_.contacts);
    figure_.drawing.ground_grid = spec_.ground_grid;
    return std::move(figure_);
  }

 private:
  void check(const Configuration& q) const {
    if (q.size() != scene_.dimension) {
      throw std::invalid_argument("a configuration of " + std::to_string(q.size()) +
                                  " values for a " + std::to_string(scene_.dimension) +
                                  "-joint robot");
    }
  }

  void addWorld() {
    for (std::size_t w = 0; w < task_.world.size(); ++w) {
      const robot::WorldBox& b = task_.world[w];
      robot::Primitive p;
      p.size = b.size;
      Rgba color = b.color ? rgba(*b.color) : palette::kObstacle;
      if (touches(figure_.contacts, {robot::BodyId::Kind::kWorld, static_cast<int>(w)})) {
        color = mix(color, palette::kCollision, 0.45);
      }
      const Eigen::Isometry3d at = b.pose.transform();
      addPrimitive(figure_.drawing, p, at, color);
      // The floor is context, not subject: presets frame what stands on it.
      if (at.translation().z() + 0.5 * b.size.z() > 0.01) extendFocus(p, at);
    }
  }

  void addGround() {
    robot::Primitive p;
    p.size = Eigen::Vector3d(16, 16, 0.002);
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation().z() = -0.0011;  // just under z = 0, so a floor box at 0 covers it
    addPrimitive(figure_.drawing, p, at, kGround);
  }

  // Whether ghost copy `ghost` (from 1) of body `body` (a link, or links().size() for the
  // carried box) at `pose` is far enough from its last drawn copy; notes it when it is.
  bool ghostMoved(std::size_t body, const Eigen::Isometry3d& pose, double size, int ghost) {
    if (ghost == 0) return true;  // a solid copy is always drawn
    if (last_ghost_.size() <= body) last_ghost_.resize(body + 1);
    std::optional<Eigen::Isometry3d>& last = last_ghost_[body];
    if (last) {
      const double turned = Eigen::AngleAxisd(last->linear().transpose() * pose.linear()).angle();
      const double moved = (pose.translation() - last->translation()).norm() + turned * size / 2;
      if (moved < kGhostSpacing * size) return false;
    }
    last = pose;
    return true;
  }

  // A link's size: the diameter of what its visual primitives reach from its frame.
  static double sizeOf(const robot::Link& link) {
    double reach = 0;
    for (const robot::VisualPrimitive& v : link.visual) reach = std::max(reach, v.shape.reach());
    return 2 * reach;
  }

  void addRobot(const Configuration& q, double alpha, int ghost,
                const std::vector<robot::Contact>& contacts, const Rgba* tint = nullptr,
                bool thin_out = true) {
    const robot::LinkPoses poses = checker_.linkPoses(q.data());
    const auto& links = task_.model.links();
    for (std::size_t l = 0; l < links.size(); ++l) {
      if (thin_out && !links[l].visual.empty() && !ghostMoved(l, poses[l], sizeOf(links[l]), ghost))
        continue;
      const bool red = touches(contacts, {robot::BodyId::Kind::kLink, static_cast<int>(l)});
      for (const robot::VisualPrimitive& v : links[l].visual) {
        Rgba c = red ? palette::kCollision : Rgba{v.rgba[0], v.rgba[1], v.rgba[2], v.rgba[3]};
        if (tint && !red) c = mix(c, *tint, kGhostTint);
        c.a *= alpha;
        addPrimitive(figure_.drawing, v.shape, poses[l], c, ghost);
        extendRobotFocus(v.shape, poses[l], ghost);
      }
    }
    if (task_.carried) {
      robot::Primitive p;
      p.size = task_.carried->size;
      const bool red = touches(contacts, {robot::BodyId::Kind::kCarried, 0});
      Rgba c = red ? palette::kCollision
                   : (task_.carried->color ? rgba(*task_.carried->color) : kCarriedDefault);
      if (tint && !red) c = mix(c, *tint, kGhostTint);
      c.a *= alpha;
      const Eigen::Isometry3d at = robot::carriedPose(task_, poses);
      if (thin_out && !ghostMoved(links.size(), at, p.size.norm(), ghost)) return;
      int layer = ghost;
      if (ghost == 0 && spec_.carried_alpha < 1) {
        c.a *= spec_.carried_alpha;
        layer = kCarriedLayer;
      }
      addPrimitive(figure_.drawing, p, at, c, layer);
      extendRobotFocus(p, at, ghost);
    }
  }

  void addTrail() {
    if (spec_.path.size() < 2) return;
    std::vector<Eigen::Vector3d> points;
    for (std::size_t i = 0; i + 1 < spec_.path.size(); ++i) {
      const Configuration& a = spec_.path[i];
      const Configuration& b = spec_.path[i + 1];
      const int steps = std::max(1, static_cast<int>(std::ceil(distance(a, b) / kTrailStep)));
      for (int k = 0; k < steps; ++k) {
        const Configuration q = lerp(a, b, static_cast<double>(k) / steps);
        points.push_back(endEffector(checker_, q.data()));
      }
    }
    points.push_back(endEffector(checker_, spec_.path.back().data()));
    // Tubes only: at this radius the gaps at the bends are below a pixel.
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (i > 0) figure_.drawing.addSegment(points[i - 1], points[i], kTrailRadius, palette::kPath);
      figure_.focus.extend(points[i]);
      figure_.robot_focus.extend(points[i]);
    }
  }

  void extendFocus(const robot::Primitive& p, const Eigen::Isometry3d& at) {
    figure_.focus.extend(worldBox(p, at));
  }

  // Ghosts count for the robot's box (what it sweeps) but not the scene's, which the solid
  // robot and the world already fill.
  void extendRobotFocus(const robot::Primitive& p, const Eigen::Isometry3d& at, int ghost) {
    if (ghost == 0) extendFocus(p, at);
    figure_.robot_focus.extend(worldBox(p, at));
  }

  const scene::Scene& scene_;
  const ArmFigureSpec& spec_;
  robot::RobotChecker checker_;
  const robot::RobotTask& task_;
  ArmFigure figure_;
  std::vector<std::optional<Eigen::Isometry3d>> last_ghost_;  // by body: its last ghost's pose
};

}  // namespace

void addPrimitive(DrawList& drawing, const robot::Primitive& p, const Eigen::Isometry3d& at,
                  Rgba color, int layer) {
  DrawItem item;
  item.shape = shapeOf(p.kind);
  item.size = p.size;
  item.pose = at * p.origin;
  item.color = color;
  item.layer = layer;
  drawing.items.push_back(item);
}

ArmFigure buildArmFigure(const scene::Scene& scene, const ArmFigureSpec& spec) {
  if (!scene.robot) throw std::invalid_argument("buildArmFigure needs a robot scene");
  return FigureBuilder(scene, spec).build();
}

Configuration configurationAlong(const std::vector<Configuration>& path, double fraction) {
  if (path.empty()) throw std::invalid_argument("configurationAlong: the path is empty");
  if (path.size() == 1) return path.front();
  const double t = std::clamp(fraction, 0.0, 1.0);
  double total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) total += distance(path[i - 1], path[i]);
  double left = t * total;  // length still to walk from the segment's start
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double len = distance(path[i - 1], path[i]);
    if (left <= len || i + 1 == path.size()) {
      return lerp(path[i - 1], path[i], len > 0 ? std::clamp(left / len, 0.0, 1.0) : 0.0);
    }
    left -= len;
  }
  return path.back();
}

std::vector<Configuration> evenlySpaced(const std::vector<Configuration>& path, int count) {
  if (path.empty() || count < 1) return {};
  if (path.size() == 1 || count == 1) return {path.front()};
  std::vector<Configuration> out;
  for (int k = 0; k < count; ++k) {
    out.push_back(configurationAlong(path, static_cast<double>(k) / (count - 1)));
  }
  return out;
}

Eigen::Vector3d endEffector(const robot::RobotChecker& checker, const double* q) {
  const robot::RobotTask& task = checker.task();
  const robot::LinkPoses poses = checker.linkPoses(q);
  if (task.carried) return robot::carriedPose(task, poses).translation();
  return poses.back().translation();
}

}  // namespace fdit::viz
