#include "fdit/viz/arm3d/camera.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "fdit/common/usage_error.h"

namespace fdit::viz {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<double> numbersAfter(const std::string& spec, std::size_t colon) {
  std::vector<double> out;
  std::stringstream in(spec.substr(colon + 1));
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v)) {
      throw UsageError("--camera " + spec + ": '" + item + "' is not a number");
    }
    out.push_back(v);
  }
  return out;
}

// The eye on the ray from the focus centre along `direction`, just far enough that all eight
// corners of the focus box are inside the field of view (with a 4 % margin).
Camera framing(const Eigen::AlignedBox3d& focus, const Eigen::Vector3d& direction,
               const Eigen::Vector3d& up, double aspect) {
  Camera c;
  c.up = up;
  c.target = focus.center();
  const Eigen::Vector3d back = direction.normalized();  // from the target towards the eye
  const Eigen::Vector3d right = (-back).cross(up).normalized();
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

Eigen::Vector3d direction(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * kDeg, el = elevation_deg * kDeg;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

Eigen::Vector3d upFor(double elevation_deg) {
  // Looking straight down, z cannot be "up": then +y is up in the picture.
  return std::abs(elevation_deg) > 89.0 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
}

Camera orbitFraming(const Eigen::AlignedBox3d& focus, double azimuth_deg, double elevation_deg,
                    double aspect) {
  return framing(focus, direction(azimuth_deg, elevation_deg), upFor(elevation_deg), aspect);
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

Eigen::Matrix4d Camera::projection(double aspect, double near, double far) const {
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
  const Eigen::Vector4d clip = projection(static_cast<double>(width) / height, 0.05, 50) * view() *
                               Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {(x + 1) * 0.5 * width, (1 - y) * 0.5 * height};
}

Camera orbitCamera(const Eigen::Vector3d& target, double azimuth_deg, double elevation_deg,
                   double distance) {
  Camera c;
  c.target = target;
  c.eye = target + distance * direction(azimuth_deg, elevation_deg);
  c.up = upFor(elevation_deg);
  return c;
}

Camera narrowed(Camera c, double fov_y_deg) {
  const double stretch = std::tan(0.5 * c.fov_y_deg * kDeg) / std::tan(0.5 * fov_y_deg * kDeg);
  c.eye = c.target + stretch * (c.eye - c.target);
  c.fov_y_deg = fov_y_deg;
  return c;
}

Camera cameraFromSpec(const std::string& spec, const Eigen::AlignedBox3d& focus, double aspect) {
  // The scene's front is -y (the robot stands between it and the shelf), its side +x.
  if (spec == "front") return orbitFraming(focus, -90, 12, aspect);
  if (spec == "side") return orbitFraming(focus, 0, 12, aspect);
  if (spec == "top") return orbitFraming(focus, -90, 90, aspect);
  if (spec == "oblique") return orbitFraming(focus, -62, 24, aspect);
  if (spec == "slot") return narrowed(orbitFraming(focus, 90, 8, aspect), 10);
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  if (colon != std::string::npos && kind == "orbit") {
    const auto v = numbersAfter(spec, colon);
    if (v.size() != 2 && v.size() != 3) {
      throw UsageError("--camera " + spec + ": expected orbit:AZIMUTH,ELEVATION[,DISTANCE]");
    }
    if (v.size() == 3 && !(v[2] > 0))
      throw UsageError("--camera " + spec + ": distance must be positive");
    if (v.size() == 3) return orbitCamera(focus.center(), v[0], v[1], v[2]);
    return orbitFraming(focus, v[0], v[1], aspect);
  }
  if (colon != std::string::npos && kind == "look") {
    const auto v = numbersAfter(spec, colon);
    if (v.size() != 6) throw UsageError("--camera " + spec + ": expected look:EX,EY,EZ,TX,TY,TZ");
    Camera c;
    c.eye = {v[0], v[1], v[2]};
    c.target = {v[3], v[4], v[5]};
    if ((c.eye - c.target).norm() < 1e-9)
      throw UsageError("--camera " + spec + ": eye equals target");
    if ((c.target - c.eye).normalized().cross(c.up).norm() < 1e-6) c.up = Eigen::Vector3d::UnitY();
    return c;
  }
  throw UsageError("--camera '" + spec +
                   "': expected front, side, top, oblique, slot, orbit:AZ,EL[,DIST] or "
                   "look:EX,EY,EZ,TX,TY,TZ");
}

}  // namespace fdit::viz
