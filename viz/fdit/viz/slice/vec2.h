#pragma once

#include <cmath>

namespace fdit::viz {

// A 2D point or vector. The same type serves the slice plane (world units, y up) and the
// canvas (pixels, y down); which one a value lives in is said by the name that holds it.
struct Vec2 {
  double x = 0, y = 0;

  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  double dot(Vec2 o) const { return x * o.x + y * o.y; }
  double length() const { return std::hypot(x, y); }
  // Rotated a quarter turn (x, y) -> (-y, x).
  Vec2 perpendicular() const { return {-y, x}; }
};

// An axis-aligned rectangle: `x, y` is the corner with the smallest coordinates.
struct Rect {
  double x = 0, y = 0, width = 0, height = 0;

  double right() const { return x + width; }
  double bottom() const { return y + height; }
  Vec2 centre() const { return {x + width / 2, y + height / 2}; }
  bool contains(Vec2 p) const { return p.x >= x && p.x <= right() && p.y >= y && p.y <= bottom(); }
};

}  // namespace fdit::viz
