#include <gtest/gtest.h>

#include "fdit/common/rng.h"
#include "fdit/robot/motion_bound.h"
#include "support/robot_fixture.h"

namespace fdit::robot {
namespace {

using testing::shelfScene;

// Points on the surface of every collision primitive and the carried box, in their link frame.
std::vector<std::pair<int, Eigen::Vector3d>> surfacePoints(const RobotTask& task) {
  std::vector<std::pair<int, Eigen::Vector3d>> out;
  auto addBox = [&](int link, const Eigen::Isometry3d& at, const Eigen::Vector3d& size) {
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d s((c & 1) ? 0.5 : -0.5, (c & 2) ? 0.5 : -0.5, (c & 4) ? 0.5 : -0.5);
      out.emplace_back(link, at * Eigen::Vector3d(s.cwiseProduct(size)));
    }
  };
  const auto& links = task.model.links();
  for (std::size_t l = 0; l < links.size(); ++l) {
    for (const Primitive& p : links[l].collision) {
      const int li = static_cast<int>(l);
      if (p.kind == Primitive::Kind::kBox) {
        addBox(li, p.origin, p.size);
        continue;
      }
      const double r = p.size.x();
      const double h = p.kind == Primitive::Kind::kCylinder ? 0.5 * p.size.z() : 0.0;
      for (int k = 0; k < 8; ++k) {
        const double a = k * 3.14159265358979 / 4;
        for (const double z : {-h, h}) {
          out.emplace_back(li, p.origin * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
        }
      }
      for (const double z : {-h - r, h + r}) {
        if (p.kind == Primitive::Kind::kSphere)
          out.emplace_back(li, p.origin * Eigen::Vector3d(0, 0, z));
      }
    }
  }
  if (task.carried)
    addBox(task.carried->link_index, task.carried->offset.transform(), task.carried->size);
  return out;
}

TEST(MotionBound, SceneResolutionMovesNoPointFartherThanTheClearance) {
  const scene::Scene& s = shelfScene();
  const MotionBound b = motionBound(*s.robot);
  ASSERT_EQ(b.lever_arms.size(), 8u);
  EXPECT_DOUBLE_EQ(b.lever_arms[0], 1.0);  // the prismatic base
  EXPECT_LE(b.points_per_step * s.resolution, 0.005);
}

TEST(MotionBound, NoSampledPointOutrunsTheBound) {
  const scene::Scene& s = shelfScene();
  const RobotTask& task = *s.robot;
  const MotionBound bound = motionBound(task);
  const auto points = surfacePoints(task);
  StableRng rng(11);
  double worst = 0;  // largest displacement / joint distance seen
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<double> a(8), b(8);
    const double step = trial % 2 ? s.resolution : 0.3;
    double norm = 0;
    std::vector<double> u(8);
    for (std::size_t i = 0; i < 8; ++i) {
      a[i] = rng.uniform(s.lower[i], s.upper[i]);
      u[i] = rng.uniform(-1, 1);
      norm += u[i] * u[i];
    }
    for (std::size_t i = 0; i < 8; ++i) b[i] = a[i] + step * u[i] / std::sqrt(norm);
    const LinkPoses pa = forwardKinematics(task.model, a.data());
    const LinkPoses pb = forwardKinematics(task.model, b.data());
    for (const auto& [link, p] : points) {
      const auto li = static_cast<std::size_t>(link);
      const double moved = (pb[li] * p - pa[li] * p).norm();
      EXPECT_LE(moved, bound.points_per_step * step + 1e-12);
      worst = std::max(worst, moved / step);
    }
  }
  // The bound is an honest worst case, not a loose one: sampled motions come within a factor 2.
  EXPECT_GT(worst, 0.5 * bound.points_per_step) << "worst " << worst;
  RecordProperty("worst_ratio", std::to_string(worst));
}

}  // namespace
}  // namespace fdit::robot
