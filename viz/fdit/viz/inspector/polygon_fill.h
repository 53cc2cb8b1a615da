#pragma once

// ImGui fills only convex polygons (and anti-aliases them only when wound one way); the slice
// figure also draws concave ones (an arrow, the goal's star). These say which is which and
// cut a simple polygon into triangles.

#include <array>
#include <vector>

#include "fdit/viz/slice/vec2.h"

namespace fdit::viz {

// Twice the signed area, positive when the points turn clockwise on a page whose y points
// down (the order ImGui's anti-aliased fill expects).
double signedArea2(const std::vector<Vec2>& points);
bool isConvex(const std::vector<Vec2>& points);
// Triangles of a simple polygon (no self-crossings) by ear clipping, as indices into
// `points`: n - 2 of them, fewer where collinear corners are cut off without a triangle.
std::vector<std::array<int, 3>> triangulate(const std::vector<Vec2>& points);

}  // namespace fdit::viz
