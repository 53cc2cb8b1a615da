#include "fdit/viz/arm3d/camera.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "fdit/common/usage_error.h"

namespace fdit::viz {
namespace {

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

}  // namespace

Camera cameraFromSpec(const std::string& spec, const Eigen::AlignedBox3d& focus, double aspect) {
  // The scene's front is -y (the robot stands between it and the shelf), its side +x.
  if (spec == "front") return framingCamera(focus, -90, 12, aspect);
  if (spec == "side") return framingCamera(focus, 0, 12, aspect);
  if (spec == "top") return framingCamera(focus, -90, 90, aspect);
  if (spec == "oblique") return framingCamera(focus, -62, 24, aspect);
  if (spec == "slot") return narrowed(framingCamera(focus, 90, 8, aspect), 10);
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
    return framingCamera(focus, v[0], v[1], aspect);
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
