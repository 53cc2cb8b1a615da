#pragma once

#include <vector>

#include "fdit/robot/robot_task.h"

namespace fdit::robot {

// How far a straight joint-space step can move the robot's collision geometry.
//
// For a point p of a body, dp/dq_i is w_i x (p - o_i) for a revolute joint i upstream of the
// body (w_i its unit axis, o_i a point on the axis) and the unit axis for a prismatic one. So
// |dp/dq_i| <= rho_i, where rho_i bounds the distance from joint i's frame origin (on its axis)
// to any point downstream, and rho_i = 1 for a prismatic joint. Along q(t) = a + t (b - a),
//   |dp/dt| <= sum_i rho_i |b_i - a_i| <= |rho|_2 |b - a|_2        (Cauchy-Schwarz),
// so no point of the robot or the carried box travels farther than L |b - a|_2 with
// L = |rho|_2. A motion check that tests states at most h apart (MotionChecker, Euclidean in
// joint space) therefore moves no point more than L h between two tested states.
struct MotionBound {
  std::vector<double> lever_arms;  // rho_i per joint variable, metres per radian (or per metre)
  double points_per_step = 0;      // L: metres of workspace travel per unit of joint distance
};

// rho_i is bounded without the configuration: the distance from a link frame to anything below
// it is at most the sum of the joint offsets on the way (plus a prismatic joint's largest
// travel) and the reach of the primitives at the end.
MotionBound motionBound(const RobotTask& task);

}  // namespace fdit::robot
