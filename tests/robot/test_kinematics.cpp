#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "fdit/common/input_error.h"
#include "fdit/common/rng.h"
#include "fdit/robot/forward_kinematics.h"
#include "fdit/robot/robot_model.h"

namespace fdit::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;

RobotModel darko() {
  std::ifstream in("scenes/darko/darko.urdf");
  std::ostringstream text;
  text << in.rdbuf();
  return RobotModel::fromUrdf(text.str(), "scenes/darko/darko.urdf");
}

// The flange (panda_link8) in the arm base's frame (panda_link0), so the base and the mount
// drop out and what is left is the Panda's own kinematics.
Eigen::Isometry3d flangeInArmBase(const RobotModel& m, const std::vector<double>& q) {
  const LinkPoses p = forwardKinematics(m, q.data());
  return p[static_cast<std::size_t>(m.findLink("panda_link0"))].inverse() *
         p[static_cast<std::size_t>(m.findLink("panda_link8"))];
}

// Franka's Craig (modified) DH table, multiplied out directly: joint i contributes
// RotX(alpha) TransX(a) RotZ(theta_i) TransZ(d); the flange adds TransZ(0.107).
Eigen::Isometry3d craigDhFlange(const double* theta) {
  struct Row {
    double a, d, alpha;
  };
  const Row rows[7] = {{0, 0.333, 0},        {0, 0, -kPi / 2},           {0, 0.316, kPi / 2},
                       {0.0825, 0, kPi / 2}, {-0.0825, 0.384, -kPi / 2}, {0, 0, kPi / 2},
                       {0.088, 0, kPi / 2}};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    t.rotate(Eigen::AngleAxisd(rows[i].alpha, Eigen::Vector3d::UnitX()));
    t.translate(Eigen::Vector3d(rows[i].a, 0, 0));
    t.rotate(Eigen::AngleAxisd(theta[i], Eigen::Vector3d::UnitZ()));
    t.translate(Eigen::Vector3d(0, 0, rows[i].d));
  }
  t.translate(Eigen::Vector3d(0, 0, 0.107));
  return t;
}

TEST(Kinematics, JointsAreTheBaseThenPandaJointsOneToSeven) {
  const RobotModel m = darko();
  ASSERT_EQ(m.dof(), 8u);
  const char* names[] = {"base_x",       "panda_joint1", "panda_joint2", "panda_joint3",
                         "panda_joint4", "panda_joint5", "panda_joint6", "panda_joint7"};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(m.joints()[static_cast<std::size_t>(m.variables()[i])].name, names[i]);
  }
  // The published limits.
  const Joint& j4 = m.joints()[static_cast<std::size_t>(m.variables()[4])];
  EXPECT_DOUBLE_EQ(j4.lower, -3.0718);
  EXPECT_DOUBLE_EQ(j4.upper, -0.0698);
  const Joint& j6 = m.joints()[static_cast<std::size_t>(m.variables()[6])];
  EXPECT_DOUBLE_EQ(j6.lower, -0.0175);
  EXPECT_DOUBLE_EQ(j6.upper, 3.7525);
}

TEST(Kinematics, ZeroConfigurationPutsTheFlangeAtTheDhSum) {
  // All joints at 0: the arm stands straight, so the flange is a7 = 0.088 forward and
  // d1 + d3 + d5 - d_flange = 0.333 + 0.316 + 0.384 - 0.107 = 0.926 up, pointing down.
  const RobotModel m = darko();
  const Eigen::Isometry3d f = flangeInArmBase(m, std::vector<double>(8, 0.0));
  EXPECT_NEAR(f.translation().x(), 0.088, 1e-9);
  EXPECT_NEAR(f.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(f.translation().z(), 0.926, 1e-9);
  EXPECT_NEAR(f.linear().col(2).z(), -1.0, 1e-9);
}

// With q1 = q3 = q5 = 0 the arm moves in the x-z plane of its base and joints 2, 4 and 6 turn
// about +y, -y and -y. Writing R(t) for the rotation of (x, z) about +y by t:
//   elbow  E = (0, 0.333) + R(q2) (0.0825, 0.316)
//   wrist  W = E + R(q2 - q4) (-0.0825, 0.384)
//   flange F = W + R(q2 - q4 - q6) (0.088, -0.107)
Eigen::Vector2d planarFlange(double q2, double q4, double q6) {
  auto rot = [](double t, Eigen::Vector2d v) {
    return Eigen::Vector2d(v.x() * std::cos(t) + v.y() * std::sin(t),
                           -v.x() * std::sin(t) + v.y() * std::cos(t));
  };
  const Eigen::Vector2d e = Eigen::Vector2d(0, 0.333) + rot(q2, {0.0825, 0.316});
  const Eigen::Vector2d w = e + rot(q2 - q4, {-0.0825, 0.384});
  return w + rot(q2 - q4 - q6, {0.088, -0.107});
}

TEST(Kinematics, ReadyPoseMatchesThePlanarHandDerivation) {
  // Franka's "ready" pose [0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4]: R(q2 - q4) = R(pi/2), so
  // W = (-0.1651, 0.6148) + (0.384, 0.0825) and F = W + (0.088, -0.107) = (0.3069, 0.5903).
  const RobotModel m = darko();
  const Eigen::Isometry3d f =
      flangeInArmBase(m, {0, 0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4});
  EXPECT_NEAR(f.translation().x(), 0.30691, 1e-4);
  EXPECT_NEAR(f.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(f.translation().z(), 0.59026, 1e-4);
  const Eigen::Vector2d hand = planarFlange(-kPi / 4, -3 * kPi / 4, kPi / 2);
  EXPECT_NEAR(f.translation().x(), hand.x(), 1e-9);
  EXPECT_NEAR(f.translation().z(), hand.y(), 1e-9);
}

TEST(Kinematics, PlanarConfigurationsMatchThePlanarFormula) {
  const RobotModel m = darko();
  const double cases[][3] = {{0.3, -1.2, 1.0}, {-0.9, -2.5, 2.2}, {1.2, -0.5, 0.4}};
  for (const auto& c : cases) {
    const Eigen::Isometry3d f = flangeInArmBase(m, {0.2, 0, c[0], 0, c[1], 0, c[2], 0.7});
    const Eigen::Vector2d hand = planarFlange(c[0], c[1], c[2]);
    EXPECT_NEAR(f.translation().x(), hand.x(), 1e-9);
    EXPECT_NEAR(f.translation().y(), 0.0, 1e-9);
    EXPECT_NEAR(f.translation().z(), hand.y(), 1e-9);
  }
}

TEST(Kinematics, RandomConfigurationsMatchTheCraigDhProduct) {
  const RobotModel m = darko();
  StableRng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> q(8);
    for (std::size_t i = 0; i < 8; ++i) {
      const Joint& j = m.joints()[static_cast<std::size_t>(m.variables()[i])];
      q[i] = rng.uniform(j.lower, j.upper);
    }
    const Eigen::Isometry3d urdf = flangeInArmBase(m, q);
    const Eigen::Isometry3d dh = craigDhFlange(q.data() + 1);
    EXPECT_LT((urdf.translation() - dh.translation()).norm(), 1e-7) << "trial " << trial;
    EXPECT_LT((urdf.linear() - dh.linear()).norm(), 1e-7) << "trial " << trial;
  }
}

TEST(Kinematics, TheBaseJointSlidesTheWholeArmAlongX) {
  const RobotModel m = darko();
  std::vector<double> q = {0, 0.4, -0.3, 0.2, -2.0, 0.1, 1.6, 0.3};
  const LinkPoses a = forwardKinematics(m, q.data());
  q[0] = 0.37;
  const LinkPoses b = forwardKinematics(m, q.data());
  for (std::size_t l = 0; l < a.size(); ++l) {
    const Eigen::Vector3d d = b[l].translation() - a[l].translation();
    if (l == 0) {
      EXPECT_NEAR(d.norm(), 0.0, 1e-12);  // the world frame stays
    } else {
      EXPECT_NEAR(d.x(), 0.37, 1e-12);
      EXPECT_NEAR(d.y(), 0.0, 1e-12);
      EXPECT_NEAR(d.z(), 0.0, 1e-12);
    }
  }
}

TEST(Kinematics, UnusableUrdfIsAnInputErrorNamingTheFile) {
  const std::string mesh =
      "<robot name='r'><link name='a'><collision><geometry><mesh filename='x.stl'/></geometry>"
      "</collision></link></robot>";
  try {
    RobotModel::fromUrdf(mesh, "r.urdf");
    FAIL() << "a mesh was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "r.urdf");
    EXPECT_NE(e.message().find("mesh"), std::string::npos) << e.what();
  }
  try {
    RobotModel::fromUrdf("<robot name='r'><link name='a'>", "broken.urdf");
    FAIL() << "broken XML was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "broken.urdf");
    EXPECT_NE(e.message().find("cannot read the URDF"), std::string::npos) << e.what();
  }
  const std::string floating =
      "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='floating'>"
      "<parent link='a'/><child link='b'/></joint></robot>";
  EXPECT_THROW(RobotModel::fromUrdf(floating, "f.urdf"), InputError);
}

// Issue 22, finding 4: urdfdom drops a shape it cannot read (a box of size "nan nan nan", an
// origin of "nan") and logs an error, so the body silently vanished; and it reads 1e308 as a
// number. Geometry and limits must be finite and of a robot's size.
std::string urdfError(const std::string& urdf) {
  try {
    RobotModel::fromUrdf(urdf, "r.urdf");
  } catch (const InputError& e) {
    return e.message();
  }
  return "";
}

std::string oneLink(const std::string& collision) {
  return "<robot name='r'><link name='a'><collision>" + collision + "</collision></link></robot>";
}

std::string twoLinks(const std::string& joint) {
  return "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='revolute'>"
         "<parent link='a'/><child link='b'/>" +
         joint + "</joint></robot>";
}

TEST(Kinematics, GeometryAndLimitsMustBeFiniteAndOfARobotsSize) {
  const std::string box = "<geometry><box size='1 1 1'/></geometry>";
  EXPECT_EQ(urdfError(oneLink(box)), "");
  EXPECT_NE(urdfError(oneLink("<geometry><box size='nan nan nan'/></geometry>"))
                .find("cannot read the URDF: Unable to parse component [nan] to a double"),
            std::string::npos);
  EXPECT_NE(urdfError(oneLink("<origin xyz='nan 0 0'/>" + box)).find("cannot read the URDF"),
            std::string::npos);
  EXPECT_EQ(urdfError(oneLink("<geometry><box size='1e308 1 1'/></geometry>")),
            "collision 1 of link 'a' has a size that is not a positive number up to 10000 m");
  EXPECT_EQ(urdfError(oneLink("<geometry><sphere radius='0'/></geometry>")),
            "collision 1 of link 'a' has a size that is not a positive number up to 10000 m");
  EXPECT_EQ(urdfError(oneLink("<origin xyz='1e9 0 0'/>" + box)),
            "collision 1 of link 'a' has an origin that is not finite numbers within 10000 m");
  const std::string axis = "<axis xyz='0 0 1'/>";
  EXPECT_EQ(urdfError(twoLinks(axis + "<limit lower='-1' upper='1' effort='1' velocity='1'/>")),
            "");
  EXPECT_EQ(urdfError(twoLinks(axis + "<limit lower='-1e300' upper='1' effort='1' velocity='1'/>")),
            "joint 'j' has limits that are not finite numbers within 10000");
  EXPECT_EQ(urdfError(twoLinks("<origin xyz='0 0 1e300'/>" + axis +
                               "<limit lower='-1' upper='1' effort='1' velocity='1'/>")),
            "joint 'j' has an origin that is not finite numbers within 10000 m");
}

// A fuzzer's find (fuzz/regressions/robot/): joints that make a loop became a cycle of
// urdfdom's shared pointers, which leaked when urdfdom then refused the file for another
// reason (a joint without its parent), and the links on the loop, not reached from the root,
// were silently no body. The joints are read before urdfdom sees the file.
TEST(Kinematics, JointsMakeATreeFromTheRoot) {
  const std::string limit =
      "<axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/>";
  const auto joint = [&](const std::string& name, const std::string& parent,
                         const std::string& child) {
    return "<joint name='" + name + "' type='revolute'><parent link='" + parent +
           "'/><child link='" + child + "'/>" + limit + "</joint>";
  };
  const auto robot = [](const std::string& body) {
    return "<robot name='r'><link name='a'/><link name='b'/><link name='c'/><link name='d'/>" +
           body + "</robot>";
  };
  EXPECT_EQ(urdfError(robot(joint("j1", "a", "b") + joint("j2", "b", "c") + joint("j3", "b", "d"))),
            "");
  EXPECT_EQ(urdfError(robot(joint("j1", "a", "b") + joint("j2", "c", "c") + joint("j3", "b", "d"))),
            "joint 'j2' has link 'c' as both its parent and its child");
  EXPECT_EQ(urdfError(robot(joint("j1", "a", "b") + joint("j2", "c", "d") + joint("j3", "d", "c"))),
            "link 'c' is on a loop of joints (through joint 'j3'); the joints of a robot make a "
            "tree");
  EXPECT_EQ(urdfError(robot(joint("j1", "a", "b") + joint("j2", "a", "c") + joint("j3", "b", "c") +
                            joint("j4", "c", "d"))),
            "link 'c' is the child of more than one joint ('j2' and 'j3')");
  // The find itself: a loop, then a joint urdfdom refuses. The loop is the message now.
  EXPECT_EQ(urdfError(robot(joint("j1", "b", "b") + "<joint name='j2' type='fixed'><child "
                                                    "link='c'/></joint>")),
            "joint 'j1' has link 'b' as both its parent and its child");
}

TEST(Kinematics, ARobotOfMoreThanAThousandShapesIsRefused) {
  std::string urdf = "<robot name='r'><link name='a'>";
  for (int i = 0; i < 1001; ++i) {
    urdf += "<collision><geometry><sphere radius='0.1'/></geometry></collision>";
  }
  urdf += "</link></robot>";
  EXPECT_EQ(urdfError(urdf),
            "the robot has more than 1000 collision and visual shapes; every state check tests "
            "pairs of them");
}

}  // namespace
}  // namespace fdit::robot
