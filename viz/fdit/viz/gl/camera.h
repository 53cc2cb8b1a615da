#pragma once

#include <Eigen/Geometry>

namespace fdit::viz {

// A pinhole camera looking from `eye` at `target`, z up unless `up` says otherwise.
struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d(3, -3, 2);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_y_deg = 35;
  // The depth range drawn, metres from the eye.
  double near = 0.05, far = 50;

  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection(double aspect) const;
  // Where a world point lands in a width x height image: pixel units, x right, y down, (0, 0)
  // the top-left corner of the top-left pixel.
  Eigen::Vector2d toPixel(const Eigen::Vector3d& p, int width, int height) const;
};

// The unit vector from a target towards an eye at `azimuth_deg` around +z from +x and
// `elevation_deg` above the horizon.
Eigen::Vector3d orbitDirection(double azimuth_deg, double elevation_deg);

// Looking at `target` from `distance` away, the eye at `azimuth_deg` and `elevation_deg`.
Camera orbitCamera(const Eigen::Vector3d& target, double azimuth_deg, double elevation_deg,
                   double distance);

// Looking at the centre of `focus` from `azimuth_deg` and `elevation_deg`, just far enough that
// the whole box is in view (with a small margin) in an image of `aspect` (width / height).
Camera framingCamera(const Eigen::AlignedBox3d& focus, double azimuth_deg, double elevation_deg,
                     double aspect);

// The same view from farther away through a lens of `fov_y_deg`: what it frames keeps its size,
// but near and far faces draw nearly alike, so a narrow gap between two bodies shows as a gap
// instead of hiding behind their near faces.
Camera narrowed(Camera camera, double fov_y_deg);

}  // namespace fdit::viz
