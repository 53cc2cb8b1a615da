#include "fdit/viz/gl/camera.h"

#include <algorithm>
#include <cmath>

namespace fdit::viz {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Eigen::Vector3d upFor(double elevation_deg) {
  // Looking straight down, z cannot be "up": then +y is up in the picture.
  return std::abs(elevation_deg) > 89.0 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
}

}  // namespace

Eigen::Matrix4d Camera::view() const {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
  const double t = 1.0 / std::tan(0.5 * fov_y_deg * kDeg);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2 * far * near / (near - far);
  m(3, 2) = -1;
  return m;
}

Eigen::Vector2d Camera::toPixel(const Eigen::Vector3d& p, int width, int height) const {
  const Eigen::Vector4d clip = projection(static_cast<double>(width) / height) * view() *
                               Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {(x + 1) * 0.5 * width, (1 - y) * 0.5 * height};
}

Eigen::Vector3d orbitDirection(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * kDeg, el = elevation_deg * kDeg;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

Camera orbitCamera(const Eigen::Vector3d& target, double azimuth_deg, double elevation_deg,
                   double distance) {
  Camera c;
  c.target = target;
  c.eye = target + distance * orbitDirection(azimuth_deg, elevation_deg);
  c.up = upFor(elevation_deg);
  return c;
}

// The eye on the ray from the focus centre, just far enough that all eight corners of the box
// are inside the field of view (with a 4 % margin).
Camera framingCamera(const Eigen::AlignedBox3d& focus, double azimuth_deg, double elevation_deg,
                     double aspect) {
  Camera c;
  c.up = upFor(elevation_deg);
  c.target = focus.center();
  const Eigen::Vector3d back = orbitDirection(azimuth_deg, elevation_deg);
  const Eigen::Vector3d right = (-back).cross(c.up).normalized();
  const Eigen::Vector3d cam_up = right.cross(-back);
  const double tan_y = std::tan(0.5 * c.fov_y_deg * kDeg), tan_x = tan_y * aspect;
  double distance = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p =
        focus.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)) - c.target;
    const double toward = p.dot(back);  // a corner nearer the eye needs more room
    distance = std::max(distance, toward + std::abs(p.dot(right)) / (0.96 * tan_x));
    distance = std::max(distance, toward + std::abs(p.dot(cam_up)) / (0.96 * tan_y));
  }
  c.eye = c.target + distance * back;
  return c;
}

Camera narrowed(Camera c, double fov_y_deg) {
  const double stretch = std::tan(0.5 * c.fov_y_deg * kDeg) / std::tan(0.5 * fov_y_deg * kDeg);
  c.eye = c.target + stretch * (c.eye - c.target);
  c.fov_y_deg = fov_y_deg;
  return c;
}

}  // namespace fdit::viz
