#pragma once

// What the 3D view's tests look for in a picture: the robot where forward kinematics puts it,
// the background elsewhere, red colliding bodies, the magenta trail. Pixels come through a
// callback so images in memory (RgbImage) and PNG files read back are checked the same way.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "fdit/robot/robot_checker.h"
#include "fdit/viz/arm3d/camera.h"
#include "fdit/viz/common/palette.h"

namespace fdit::viz::test {

using PixelAt = std::function<Rgba(int x, int y)>;

inline double difference(const Rgba& a, const Rgba& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}
inline bool isRed(const Rgba& c) {
  return c.r > 0.3 && c.r > 2.5 * c.g && c.r > 2.5 * c.b;
}
inline bool isMagenta(const Rgba& c) {
  return c.r > c.g + 0.2 && c.b > c.g + 0.2;
}

inline int countPixels(const PixelAt& at, int width, int height,
                       const std::function<bool(const Rgba&)>& is) {
  int n = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) n += is(at(x, y)) ? 1 : 0;
  }
  return n;
}

// Points on every visual primitive of the robot at q and on the carried box, in the world:
// the 27 points of a 3 x 3 x 3 grid over each primitive's bounding box.
inline std::vector<Eigen::Vector3d> robotSurface(const robot::RobotChecker& c,
                                                 const std::vector<double>& q) {
  std::vector<Eigen::Vector3d> out;
  const auto poses = c.linkPoses(q.data());
  const auto& links = c.task().model.links();
  auto grid = [&out](const Eigen::Isometry3d& at, const Eigen::Vector3d& half) {
    for (int k = 0; k < 27; ++k) {
      const Eigen::Vector3d s(k % 3 - 1, (k / 3) % 3 - 1, k / 9 - 1);
      out.push_back(at * Eigen::Vector3d(s.cwiseProduct(half)));
    }
  };
  for (std::size_t l = 0; l < links.size(); ++l) {
    for (const auto& v : links[l].visual) {
      const bool box = v.shape.kind == robot::Primitive::Kind::kBox;
      Eigen::Vector3d half =
          box ? Eigen::Vector3d(0.5 * v.shape.size) : Eigen::Vector3d::Constant(v.shape.size.x());
      if (v.shape.kind == robot::Primitive::Kind::kCylinder) half.z() = 0.5 * v.shape.size.z();
      grid(poses[l] * v.shape.origin, half);
    }
  }
  if (c.task().carried) {
    grid(robot::carriedPose(c.task(), poses), 0.5 * c.task().carried->size);
  }
  return out;
}

// For a picture of the robot alone (no world, no grid) at q seen by `camera`: the pixel under
// every visual primitive's centre is not background, and every pixel 3 px or more outside the
// projected extent of the robot's surface is background, exactly. Returns how many centres and
// outside pixels were checked, so a test can insist there were enough.
struct RobotAloneChecks {
  int centres = 0, outside = 0;
};

inline RobotAloneChecks expectRobotAloneAt(const PixelAt& at, int width, int height,
                                           const Camera& camera, const robot::RobotChecker& checker,
                                           const std::vector<double>& q, const Rgba& background,
                                           const std::string& what) {
  RobotAloneChecks checks;
  const auto poses = checker.linkPoses(q.data());
  const auto& links = checker.task().model.links();
  for (std::size_t l = 0; l < links.size(); ++l) {
    for (const auto& v : links[l].visual) {
      ++checks.centres;
      const Eigen::Vector2d p =
          camera.toPixel(poses[l] * v.shape.origin.translation(), width, height);
      EXPECT_TRUE(p.x() >= 0 && p.y() >= 0 && p.x() < width && p.y() < height)
          << what << ": " << links[l].name << " projects outside the image";
      if (!(p.x() >= 0 && p.y() >= 0 && p.x() < width && p.y() < height)) continue;
      EXPECT_GT(difference(at(int(p.x()), int(p.y())), background), 0.05)
          << what << ": " << links[l].name << " at " << p.transpose() << " is background";
    }
  }
  Eigen::AlignedBox2d extent;
  for (const auto& p : robotSurface(checker, q)) extent.extend(camera.toPixel(p, width, height));
  int wrong = 0;
  for (int y = 0; y < height; y += 3) {
    for (int x = 0; x < width; x += 3) {
      if (extent.exteriorDistance(Eigen::Vector2d(x + 0.5, y + 0.5)) < 3) continue;
      ++checks.outside;
      if (difference(at(x, y), background) >= 1.5 / 255) {
        if (++wrong <= 3) ADD_FAILURE() << what << ": pixel " << x << ", " << y << " is drawn";
      }
    }
  }
  EXPECT_EQ(wrong, 0) << what;
  return checks;
}

}  // namespace fdit::viz::test
