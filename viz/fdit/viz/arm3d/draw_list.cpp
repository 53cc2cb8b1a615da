#include "fdit/viz/arm3d/draw_list.h"

namespace fdit::viz {

void DrawList::add(const robot::Primitive& p, const Eigen::Isometry3d& at, Rgba color, int ghost) {
  DrawItem item;
  item.kind = p.kind;
  item.size = p.size;
  item.pose = at * p.origin;
  item.color = color;
  item.ghost = ghost;
  items.push_back(item);
}

void DrawList::addSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                          Rgba color) {
  const Eigen::Vector3d d = b - a;
  if (d.norm() < 1e-12) return;
  DrawItem item;
  item.kind = robot::Primitive::Kind::kCylinder;
  item.size = Eigen::Vector3d(radius, radius, d.norm());
  item.pose = Eigen::Isometry3d::Identity();
  item.pose.translation() = 0.5 * (a + b);
  item.pose.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  item.color = color;
  items.push_back(item);
}

Eigen::AlignedBox3d DrawList::bounds() const {
  Eigen::AlignedBox3d box;
  for (const DrawItem& item : items) {
    robot::Primitive p;
    p.kind = item.kind;
    p.size = item.size;
    const double r = p.reach();
    box.extend(item.pose.translation() - Eigen::Vector3d::Constant(r));
    box.extend(item.pose.translation() + Eigen::Vector3d::Constant(r));
  }
  return box;
}

}  // namespace fdit::viz
