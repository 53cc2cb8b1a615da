#include "fdit/viz/inspector/polygon_fill.h"

#include <cmath>

namespace fdit::viz {
namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Whether p lies inside or on triangle abc, whose corners turn the way `sign` says.
bool inTriangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c, double sign) {
  return sign * cross(a, b, p) >= 0 && sign * cross(b, c, p) >= 0 && sign * cross(c, a, p) >= 0;
}

}  // namespace

double signedArea2(const std::vector<Vec2>& points) {
  double sum = 0;
  for (std::size_t i = 0, n = points.size(); i < n; ++i) {
    const Vec2 a = points[i], b = points[(i + 1) % n];
    sum += a.x * b.y - b.x * a.y;
  }
  return sum;
}

bool isConvex(const std::vector<Vec2>& points) {
  const std::size_t n = points.size();
  if (n < 4) return true;
  int turn = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = cross(points[i], points[(i + 1) % n], points[(i + 2) % n]);
    if (c == 0) continue;
    const int s = c > 0 ? 1 : -1;
    if (turn != 0 && s != turn) return false;
    turn = s;
  }
  return true;
}

std::vector<std::array<int, 3>> triangulate(const std::vector<Vec2>& points) {
  std::vector<std::array<int, 3>> triangles;
  const int n = static_cast<int>(points.size());
  if (n < 3) return triangles;
  const double sign = signedArea2(points) >= 0 ? 1 : -1;
  std::vector<int> left(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) left[static_cast<std::size_t>(i)] = i;
  // Each pass cuts off an ear: a convex corner whose triangle holds no other corner. A simple
  // polygon always has one; a self-crossing one may run out, and what is left is not filled.
  while (left.size() > 3) {
    bool cut = false;
    const std::size_t m = left.size();
    for (std::size_t i = 0; i < m; ++i) {
      const int ia = left[(i + m - 1) % m], ib = left[i], ic = left[(i + 1) % m];
      const Vec2 a = points[static_cast<std::size_t>(ia)], b = points[static_cast<std::size_t>(ib)],
                 c = points[static_cast<std::size_t>(ic)];
      const double turn = sign * cross(a, b, c);
      if (turn < 0) continue;  // a reflex corner
      bool empty = true;
      for (const int j : left) {
        if (j == ia || j == ib || j == ic) continue;
        if (turn > 0 && inTriangle(points[static_cast<std::size_t>(j)], a, b, c, sign)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      if (turn > 0) triangles.push_back({ia, ib, ic});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
      cut = true;
      break;
    }
    if (!cut) return triangles;
  }
  if (left.size() == 3) triangles.push_back({left[0], left[1], left[2]});
  return triangles;
}

}  // namespace fdit::viz
