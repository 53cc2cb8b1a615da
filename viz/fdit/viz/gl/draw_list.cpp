#include "fdit/viz/gl/draw_list.h"

#include <algorithm>

namespace fdit::viz {
namespace {

Eigen::Isometry3d alongSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = 0.5 * (a + b);
  pose.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
  return pose;
}

}  // namespace

double DrawItem::reach() const {
  switch (shape) {
    case Shape::kBox:
      return 0.5 * size.norm();
    case Shape::kCylinder:
    case Shape::kCone:
      return Eigen::Vector2d(size.x(), 0.5 * size.z()).norm();
    case Shape::kSphere:
      return size.x();
  }
  return size.norm();
}

void DrawList::addSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                          Rgba color, int layer) {
  const double length = (b - a).norm();
  if (length < 1e-12) return;
  DrawItem item;
  item.shape = Shape::kCylinder;
  item.size = Eigen::Vector3d(radius, radius, length);
  item.pose = alongSegment(a, b);
  item.color = color;
  item.layer = layer;
  items.push_back(item);
}

void DrawList::addArrow(const Eigen::Vector3d& tail, const Eigen::Vector3d& tip, double radius,
                        double head_length, Rgba color) {
  const double length = (tip - tail).norm();
  if (length < 1e-12) return;
  const double head = std::min(head_length, 0.6 * length);
  const Eigen::Vector3d neck = tip + (tail - tip) * (head / length);
  addSegment(tail, neck, radius, color);
  DrawItem cone;
  cone.shape = Shape::kCone;
  cone.size = Eigen::Vector3d(2.5 * radius, 2.5 * radius, head);
  cone.pose = alongSegment(neck, tip);
  cone.color = color;
  items.push_back(cone);
}

void DrawList::addSphere(const Eigen::Vector3d& centre, double radius, Rgba color, int layer,
                         bool coarse) {
  DrawItem item;
  item.shape = Shape::kSphere;
  item.size = Eigen::Vector3d::Constant(radius);
  item.pose = Eigen::Translation3d(centre) * Eigen::Isometry3d::Identity();
  item.color = color;
  item.layer = layer;
  item.coarse = coarse;
  items.push_back(item);
}

Eigen::AlignedBox3d DrawList::bounds() const {
  Eigen::AlignedBox3d box;
  for (const DrawItem& item : items) {
    const double r = item.reach();
    box.extend(item.pose.translation() - Eigen::Vector3d::Constant(r));
    box.extend(item.pose.translation() + Eigen::Vector3d::Constant(r));
  }
  return box;
}

int DrawList::nextLayer() const {
  int top = 0;
  for (const DrawItem& item : items) top = std::max(top, item.layer);
  return top + 1;
}

}  // namespace fdit::viz
