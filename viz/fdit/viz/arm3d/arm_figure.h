#pragma once

#include <vector>

#include "fdit/robot/robot_checker.h"
#include "fdit/scene/scene.h"
#include "fdit/viz/gl/draw_list.h"

namespace fdit::viz {

using Configuration = std::vector<double>;

// What a 3D figure of a robot scene shows.
struct ArmFigureSpec {
  std::vector<Configuration> solid;  // drawn opaque; colliding bodies red (highlight_collisions)
  std::vector<Configuration> path;   // a path: translucent ghosts along it, end-effector trail
  // Evenly spaced along `path`, both ends included. A body's ghost is drawn only where it has
  // moved at least half its own size since its last ghost (the first always is), so a slowly
  // driving base leaves a few readable copies, not one smeared block.
  int ghosts = 20;
  // Translucent copies of the robot each drawn whole (no thinning out), e.g. a query's charges:
  // tinted, and with their colliding bodies red when `contacts_red`.
  struct GhostRobot {
    Configuration q;
    Rgba tint;
    bool contacts_red = false;
  };
  std::vector<GhostRobot> ghost_robots;
  // The solid copies' carried box: below 1 it is translucent, so what lies at its centre (the
  // tool point a query view marks) shows through.
  double carried_alpha = 1;
  bool highlight_collisions = true;
  bool ground_grid = true;
  bool world = true;  // the scene's boxes (off: the robot alone)
};

struct ArmFigure {
  DrawList drawing;
  Eigen::AlignedBox3d focus;        // what camera presets frame: all but the floor
  Eigen::AlignedBox3d robot_focus;  // the robot alone: its solid copies, ghosts and trail
  // The carried box where the scene's goal holds it (empty without a carried box): what
  // --frame slot frames, so the clearance around it shows.
  Eigen::AlignedBox3d slot_focus;
  std::vector<robot::Contact> contacts;  // colliding pairs of the solid configurations
};

// Builds the drawing from the scene (scene.robot must be set). Link poses and contacts come
// from robot::RobotChecker; this never computes kinematics itself.
ArmFigure buildArmFigure(const scene::Scene& scene, const ArmFigureSpec& spec);

// The configuration a `fraction` (clamped to [0, 1]) of the way along the path by joint-space
// length: 0 the first waypoint, 1 the last, 0.5 the middle. Throws std::invalid_argument for an
// empty path.
Configuration configurationAlong(const std::vector<Configuration>& path, double fraction);

// `count` configurations evenly spaced along the path by joint-space length, both ends included
// (count >= 2; a one-state path gives that state).
std::vector<Configuration> evenlySpaced(const std::vector<Configuration>& path, int count);

// A robot primitive placed at `at` (its own origin applied), in translucent `layer` or opaque.
void addPrimitive(DrawList& drawing, const robot::Primitive& p, const Eigen::Isometry3d& at,
                  Rgba color, int layer = 0);

// The point the trail follows: the carried box's centre, else the origin of the last link.
Eigen::Vector3d endEffector(const robot::RobotChecker& checker, const double* q);

}  // namespace fdit::viz
