#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "fdit/viz/common/palette.h"

namespace fdit::viz {

// The unit solids every 3D picture is made of (unit_meshes.h), each scaled and placed.
enum class Shape {
  kBox,       // size: edge lengths
  kCylinder,  // size: (radius, -, length) along its local z, centred
  kSphere,    // size: (radius, -, -)
  kCone,      // size: (base radius, -, height) along its local z, centred, apex at +z
};

// One solid to draw: a scaled unit shape placed in the world.
struct DrawItem {
  Shape shape = Shape::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Rgba color{0.7, 0.7, 0.7, 1.0};
  // 0: opaque; n > 0: member of translucent layer n, drawn as one surface (its nearest face
  // only) so overlapping parts of one layer do not darken each other.
  int layer = 0;
  // A coarse mesh: for many small marks (sample dots), where a fine one costs vertices and
  // looks the same.
  bool coarse = false;

  // The largest distance from the item's centre to any of its points.
  double reach() const;
};

// Everything a 3D view shows, independent of how it is rasterised.
struct DrawList {
  std::vector<DrawItem> items;
  bool ground_grid = true;  // grid lines on z = 0
  Rgba background{0.78, 0.84, 0.92};

  // A cylinder of `radius` from a to b (nothing when they coincide).
  void addSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, Rgba color,
                  int layer = 0);
  // A shaft of `radius` from `tail` ending in a cone head of `head_length` (at most 60 % of
  // the arrow) and 2.5 times the shaft's radius, its apex at `tip`.
  void addArrow(const Eigen::Vector3d& tail, const Eigen::Vector3d& tip, double radius,
                double head_length, Rgba color);
  void addSphere(const Eigen::Vector3d& centre, double radius, Rgba color, int layer = 0,
                 bool coarse = false);
  // The world box containing every item (each item's bounding sphere).
  Eigen::AlignedBox3d bounds() const;
  // The next free translucent layer number.
  int nextLayer() const;
};

}  // namespace fdit::viz
