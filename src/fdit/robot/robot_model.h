#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace fdit::robot {

// A solid primitive placed in a link's (or the world's) frame. Collision and drawing use the
// same three kinds; a capsule is written in URDF as a cylinder with a sphere on each end.
struct Primitive {
  enum class Kind { kBox, kCylinder, kSphere };
  Kind kind = Kind::kBox;
  // Box: edge lengths. Cylinder: (radius, radius, length along its local z). Sphere: (r, r, r).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();

  // The largest distance from the frame it is placed in to any of its points.
  double reach() const;
};

struct VisualPrimitive {
  Primitive shape;
  std::array<double, 4> rgba{0.7, 0.7, 0.7, 1.0};  // URDF material colour (gray when none)
};

struct Link {
  std::string name;
  int parent_joint = -1;  // -1 for the root
  std::vector<Primitive> collision;
  std::vector<VisualPrimitive> visual;
};

struct Joint {
  enum class Type { kFixed, kRevolute, kPrismatic };
  std::string name;
  Type type = Type::kFixed;
  int parent = -1;  // link indices
  int child = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame in parent frame at 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the joint frame
  int variable = -1;                                         // index into q; -1 when fixed
  double lower = 0, upper = 0;                               // limits of a moving joint
};

// A robot's kinematic tree and primitive geometry, read from URDF. Joint variables (the
// planner's q) are the moving joints in depth-first order from the root, siblings by joint name,
// so a serial chain numbers its joints from the base outwards.
class RobotModel {
 public:
  // Parses URDF text (urdfdom). Throws InputError at `label` for anything it cannot use: XML or
  // URDF errors, meshes, floating, planar or mimic joints, joints without limits.
  static RobotModel fromUrdf(const std::string& urdf_text, const std::string& label);

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  // Parents before children (the order forward kinematics walks them).
  const std::vector<Joint>& joints() const { return joints_; }
  std::size_t dof() const { return variables_.size(); }
  // The joint index of each variable.
  const std::vector<int>& variables() const { return variables_; }
  int findLink(const std::string& name) const;  // -1 when there is none

 private:
  std::string name_;
  std::vector<Link> links_;  // links_[0] is the root
  std::vector<Joint> joints_;
  std::vector<int> variables_;
};

}  // namespace fdit::robot
