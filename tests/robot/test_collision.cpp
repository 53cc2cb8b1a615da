#include <gtest/gtest.h>

#include "fdit/robot/robot_checker.h"
#include "fdit/scene/scene_checkers.h"
#include "support/robot_fixture.h"

namespace fdit::robot {
namespace {

using testing::hasContact;
using testing::linkBody;
using testing::shelfScene;
using testing::worldBody;

const BodyId kCarried{BodyId::Kind::kCarried, 0};

// The carried box's axis-aligned extent at q (the scene keeps it axis-aligned at the goal).
Eigen::AlignedBox3d carriedExtent(const RobotChecker& c, const std::vector<double>& q) {
  const Eigen::Isometry3d pose = carriedPose(c.task(), c.linkPoses(q.data()));
  const Eigen::Vector3d half = 0.5 * c.task().carried->size;
  Eigen::AlignedBox3d box;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d s((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
    box.extend(pose * Eigen::Vector3d(s.cwiseProduct(half)));
  }
  return box;
}

Eigen::AlignedBox3d worldExtent(const RobotTask& task, const std::string& label) {
  const WorldBox& b = task.world[static_cast<std::size_t>(worldBody(task, label).index)];
  const Eigen::Vector3d c(b.pose.xyz[0], b.pose.xyz[1], b.pose.xyz[2]);
  return {c - 0.5 * b.size, c + 0.5 * b.size};
}

TEST(Collision, StartAndGoalAreFree) {
  const scene::Scene& s = shelfScene();
  const auto c = scene::makeRobotChecker(s);
  EXPECT_TRUE(c.isValid(s.start.data())) << describeContacts(c, s.start.data());
  EXPECT_TRUE(c.isValid(s.goal.data())) << describeContacts(c, s.goal.data());
}

TEST(Collision, StartHoldsTheContainerJustAboveThePallet) {
  const scene::Scene& s = shelfScene();
  const auto c = scene::makeRobotChecker(s);
  const auto box = carriedExtent(c, s.start);
  const auto pallet = worldExtent(c.task(), "pallet");
  EXPECT_NEAR(box.min().z() - pallet.max().z(), 0.020, 1e-4);
  EXPECT_TRUE(box.min().x() > pallet.min().x() && box.max().x() < pallet.max().x());
  EXPECT_TRUE(box.min().y() > pallet.min().y() && box.max().y() < pallet.max().y());
}

TEST(Collision, GoalHasTheContainerInTheSlotWithFiveMillimetresEachSide) {
  const scene::Scene& s = shelfScene();
  const auto c = scene::makeRobotChecker(s);
  const auto& task = c.task();
  const auto box = carriedExtent(c, s.goal);
  const auto left = worldExtent(task, "large container left");
  const auto right = worldExtent(task, "large container right");
  const auto board = worldExtent(task, "shelf board 2");
  // Between the two: 5 mm to each, measured on the boxes and by FCL.
  EXPECT_NEAR(box.min().x() - left.max().x(), 0.005, 1e-4);
  EXPECT_NEAR(right.min().x() - box.max().x(), 0.005, 1e-4);
  EXPECT_NEAR(c.distance(s.goal.data(), kCarried, worldBody(task, "large container left")), 0.005,
              2e-4);
  EXPECT_NEAR(c.distance(s.goal.data(), kCarried, worldBody(task, "large container right")), 0.005,
              2e-4);
  // Its back 10 mm past their fronts, 30 mm above the board, below their tops.
  EXPECT_NEAR(box.max().y() - left.min().y(), 0.010, 1e-4);
  EXPECT_NEAR(box.min().z() - board.max().z(), 0.030, 1e-4);
  EXPECT_LT(box.min().z(), left.max().z());
}

TEST(Collision, ShiftingAlongTheSlotTellsInsideFromTouching) {
  // The base joint moves everything along x, across the slot: 4 mm keeps 1 mm of clearance,
  // 5.1 mm pushes the container 0.1 mm into a large container.
  const scene::Scene& s = shelfScene();
  const auto c = scene::makeRobotChecker(s);
  const auto& task = c.task();
  for (const double sign : {-1.0, 1.0}) {
    const BodyId wall =
        worldBody(task, sign < 0 ? "large container left" : "large container right");
    std::vector<double> q = s.goal;
    q[0] = s.goal[0] + sign * 0.004;
    EXPECT_TRUE(c.isValid(q.data())) << describeContacts(c, q.data());
    EXPECT_NEAR(c.distance(q.data(), kCarried, wall), 0.001, 2e-4);
    q[0] = s.goal[0] + sign * 0.0051;
    EXPECT_FALSE(c.isValid(q.data()));
    EXPECT_TRUE(hasContact(c.contacts(q.data()), kCarried, wall));
  }
}

TEST(Collision, ClearlyFreeAndClearlyInTheShelf) {
  const scene::Scene& s = shelfScene();
  const auto c = scene::makeRobotChecker(s);
  const auto& task = c.task();
  // The container held in front of the shelf, well clear of everything.
  const std::vector<double> free = {0.0,       0.125546,  -0.565639, -0.087192,
                                    -2.097644, -0.046721, 1.533766,  -0.735248};
  EXPECT_TRUE(c.isValid(free.data())) << describeContacts(c, free.data());
  for (std::size_t w = 0; w < task.world.size(); ++w) {
    EXPECT_GT(c.distance(free.data(), kCarried, {BodyId::Kind::kWorld, static_cast<int>(w)}), 0.02)
        << task.world[w].label;
  }
  // The goal with the base 10 cm to the left: the container deep in the left large container.
  std::vector<double> in_container = s.goal;
  in_container[0] -= 0.10;
  EXPECT_FALSE(c.isValid(in_container.data()));
  EXPECT_TRUE(hasContact(c.contacts(in_container.data()), kCarried,
                         worldBody(task, "large container left")));
  // Shoulder and elbow pushed down: the container through shelf board 2.
  std::vector<double> in_board = s.goal;
  in_board[2] += 0.36;
  in_board[4] += 0.31;
  EXPECT_FALSE(c.isValid(in_board.data()));
  EXPECT_TRUE(hasContact(c.contacts(in_board.data()), kCarried, worldBody(task, "shelf board 2")));
}

TEST(Collision, SelfCollisionIsCheckedBetweenNonAdjacentLinksOnly) {
  const scene::Scene& s = shelfScene();
  const auto c = scene::makeRobotChecker(s);
  const auto& task = c.task();
  RobotCollision collision(task);
  auto link = [&](const char* n) { return linkBody(task, n); };
  // Adjacent (one joint between) or rigidly joined: never a contact.
  EXPECT_FALSE(collision.checksPair(link("panda_link1"), link("panda_link2")));
  EXPECT_FALSE(collision.checksPair(link("panda_link7"), link("panda_hand")));
  EXPECT_FALSE(collision.checksPair(link("panda_link6"), link("panda_hand")));
  EXPECT_FALSE(collision.checksPair(kCarried, link("panda_hand")));
  EXPECT_FALSE(collision.checksPair(kCarried, link("panda_link6")));
  EXPECT_FALSE(collision.checksPair(link("base_link"), link("panda_link0")));
  EXPECT_TRUE(collision.checksPair(link("panda_link5"), link("panda_link7")));
  EXPECT_TRUE(collision.checksPair(kCarried, link("panda_link5")));
  EXPECT_TRUE(collision.checksPair(link("base_link"), link("panda_link2")));
  // Wrist folded flat (q6 near its lower limit): the flange housing meets the forearm.
  const std::vector<double> folded = {0, 0, 0, 0, -1.5, 0, 0.02, 0};
  EXPECT_TRUE(hasContact(c.contacts(folded.data()), link("panda_link5"), link("panda_link7")));
  EXPECT_FALSE(c.isValid(folded.data()));
}

TEST(Collision, OutOfBoundsIsInvalid) {
  const scene::Scene& s = shelfScene();
  const auto c = scene::makeRobotChecker(s);
  std::vector<double> q = s.goal;
  q[4] = -0.05;  // panda_joint4's upper limit is -0.0698
  EXPECT_FALSE(c.isValid(q.data()));
}

TEST(Collision, MotionChecksSeeTheSlotWalls) {
  const scene::Scene& s = shelfScene();
  const auto states = scene::makeStateChecker(s);
  const auto motion = scene::makeMotionChecker(s, *states);
  std::vector<double> inside = s.goal, through = s.goal;
  inside[0] -= 0.004;
  // Base 25 cm left, shoulder tilted back: the container ends clear in front of the left large
  // container, but the straight motion there starts sideways, into that container.
  through[0] -= 0.25;
  through[2] = -0.7;
  ASSERT_TRUE(states->isValid(through.data()));
  std::uint64_t checks = 0;
  EXPECT_TRUE(motion->isValid(s.goal.data(), inside.data(), &checks));
  EXPECT_FALSE(motion->isValid(s.goal.data(), through.data(), &checks));
  EXPECT_GT(checks, 0u);
}

}  // namespace
}  // namespace fdit::robot
