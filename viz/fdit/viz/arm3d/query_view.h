#pragma once

// One refinement step of a neighbour query on a robot scene, in 3D: what `fdit render3d
// --query`, the gallery's fig3-darko and the inspector's 3D view draw (docs/design.md, "The
// query in 3D"). Every mark is a configuration's tool point (endEffector: the carried box's
// centre, the point the path trail follows):
//
// - the query vertex as the solid robot (its carried box translucent, so its centre shows);
// - each charge of the step at its tool point, blue valid and red invalid, its radius by |F_i|
//   on the 2D figures' log scale (ArrowScale), with a thin line to the vertex's tool point;
//   the query's neighbours (what it handed the planner) with a thick dark line instead;
// - the resultant force as a green arrow at the tool point: the tool's motion J(q)·F̂ for a
//   joint step along F (tool_motion.h), as long as a joint step of the search radius ρ moves it;
// - the search area: the tool points of configurations spread over the step's ellipsoid
//   boundary (x + semi-axes · u for unit u), as one translucent orange cloud (drawn whole; the
//   default camera frames the tool point and its charges);
// - the moment's other samples as small dots, optional ghost robots for the charges.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "fdit/scene/scene.h"
#include "fdit/viz/arm3d/arm_figure.h"
#include "fdit/viz/slice/slice_frame.h"

namespace fdit::viz {

enum class ChargeGhosts { kNone, kCharges, kInvalid };
// "none", "charges", "invalid"; std::invalid_argument otherwise.
ChargeGhosts parseChargeGhosts(const std::string& text);

struct QueryViewOptions {
  ChargeGhosts ghosts = ChargeGhosts::kNone;
  bool samples = true;  // the moment's samples that are not charges, as small dots
  bool world = true;
  bool ground_grid = true;
  int search_configurations = 600;  // on the ellipsoid boundary (plus its 2n axis tips)
  // The log scale's decades for the charge sizes; default what the step's charges span. The
  // steps of one query share one (queryDecades), so a size means the same in each.
  std::optional<double> decades;
};

struct QueryView {
  ArmFigure figure;      // the drawing and the foci of arm figures (scene, robot, slot)
  Eigen::Vector3d tool;  // the query vertex's tool point
  std::vector<Eigen::Vector3d> charge_tools;  // per charge of the step
  std::vector<double> charge_radii;           // m, per charge
  std::size_t neighbour_links = 0;            // thick lines drawn (neighbours found)
  std::size_t sample_dots = 0;
  // The resultant as drawn: tail at the tool point, tip along toolVelocity(F).
  std::optional<Eigen::Vector3d> force_tip;
  double tool_speed = 0;  // |J(q)·F̂|: metres of tool motion per unit joint step along F
  double radius = 0;      // ρ of the step
  std::vector<Eigen::Vector3d> search_tools;  // empty when the step has no ellipsoid (arm)
  Eigen::AlignedBox3d query_focus;            // the tool point and its charges: the default framing
  double decades = 1;                         // of the charge-size scale in use
};

// The shared decades of the charge-size scale for every step of the frame's query.
double queryDecades(const SliceFrame& frame);

// The frame must hold a query (frame.query) on the scene's robot. std::invalid_argument when
// it does not, or its coordinates do not fit the robot.
QueryView buildQueryView(const scene::Scene& scene, const SliceFrame& frame,
                         const QueryViewOptions& options = {});

// What a camera frames by default: the tool point, the charges and the arrow's tip, with room
// around them for the marks.
Eigen::AlignedBox3d queryFraming(const QueryView& view);

// The unit directions used for the search area's boundary: the 2n axis directions ±e_i, then
// `count` directions from a fixed pseudo-random sequence (the same on every machine).
std::vector<std::vector<double>> boundaryDirections(std::size_t dimension, int count);

}  // namespace fdit::viz
