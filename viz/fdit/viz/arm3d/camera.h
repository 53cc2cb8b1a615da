#pragma once

#include <Eigen/Geometry>
#include <string>

#include "fdit/viz/gl/camera.h"

namespace fdit::viz {

// A camera from a command-line spec, framing `focus` (the box of what matters) in an image of
// the given aspect (width / height). Presets: front, side, top and oblique (a Fig. 4-like view
// from the front right), and slot: from behind the shelf (+y), low, through a 10° lens, for
// `focus` the carried box in its slot (the robot's arm hides it from the front). orbit:AZ,EL[,DIST]
// is degrees of azimuth and elevation and a distance in metres (default: framing `focus`);
// look:EX,EY,EZ,TX,TY,TZ is eye and target in metres. Throws UsageError naming the spec for
// anything else.
Camera cameraFromSpec(const std::string& spec, const Eigen::AlignedBox3d& focus, double aspect);

}  // namespace fdit::viz
