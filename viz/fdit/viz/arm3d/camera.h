#pragma once

#include <Eigen/Geometry>
#include <string>

namespace fdit::viz {

// A pinhole camera looking from `eye` at `target`, z up unless `up` says otherwise.
struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d(3, -3, 2);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_y_deg = 35;

  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection(double aspect, double near, double far) const;
  // Where a world point lands in a width x height image: pixel units, x right, y down, (0, 0)
  // the top-left corner of the top-left pixel.
  Eigen::Vector2d toPixel(const Eigen::Vector3d& p, int width, int height) const;
};

// Looking at `target` from `distance` away, the eye at `azimuth_deg` around +z from +x and
// `elevation_deg` above the horizon.
Camera orbitCamera(const Eigen::Vector3d& target, double azimuth_deg, double elevation_deg,
                   double distance);

// The same view from farther away through a lens of `fov_y_deg`: what it frames keeps its size,
// but near and far faces draw nearly alike, so a narrow gap between two bodies shows as a gap
// instead of hiding behind their near faces.
Camera narrowed(Camera camera, double fov_y_deg);

// A camera from a command-line spec, framing `focus` (the box of what matters) in an image of
// the given aspect (width / height). Presets: front, side, top and oblique (a Fig. 4-like view
// from the front right), and slot: from behind the shelf (+y), low, through a 10° lens, for
// `focus` the carried box in its slot (the robot's arm hides it from the front). orbit:AZ,EL[,DIST]
// is degrees of azimuth and elevation and a distance in metres (default: framing `focus`);
// look:EX,EY,EZ,TX,TY,TZ is eye and target in metres. Throws UsageError naming the spec for
// anything else.
Camera cameraFromSpec(const std::string& spec, const Eigen::AlignedBox3d& focus, double aspect);

}  // namespace fdit::viz
