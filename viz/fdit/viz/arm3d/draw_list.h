#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "fdit/robot/robot_model.h"
#include "fdit/viz/common/palette.h"

namespace fdit::viz {

// One solid to draw: a scaled unit primitive placed in the world.
struct DrawItem {
  robot::Primitive::Kind kind = robot::Primitive::Kind::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // as robot::Primitive::size
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Rgba color{0.7, 0.7, 0.7, 1.0};
  int ghost = 0;  // 0: opaque; n > 0: translucent copy n of the robot, drawn as one layer
};

// Everything a 3D view shows, independent of how it is rasterised.
struct DrawList {
  std::vector<DrawItem> items;
  bool ground_grid = true;  // grid lines on z = 0
  Rgba background{0.78, 0.84, 0.92};

  void add(const robot::Primitive& p, const Eigen::Isometry3d& at, Rgba color, int ghost = 0);
  // A cylinder of `radius` from a to b (nothing when they coincide).
  void addSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, Rgba color);
  // The world box containing every item (each item's bounding sphere).
  Eigen::AlignedBox3d bounds() const;
};

}  // namespace fdit::viz
