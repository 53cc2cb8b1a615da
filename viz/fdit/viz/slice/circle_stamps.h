#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>

#include "fdit/viz/slice/canvas.h"

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace fdit::viz {

// Small circles drawn onto a raster by stamping a pre-rendered copy instead of filling a
// path: a figure's thousands of sample dots differ only in position, and a stamp costs a
// fraction of Cairo's path fill. Positions are kept to a quarter pixel (a stamp exists for
// each of the 16 sub-pixel offsets), which no one can see at a dot's edge.
class CircleStamps {
 public:
  CircleStamps() = default;
  ~CircleStamps();
  CircleStamps(const CircleStamps&) = delete;
  CircleStamps& operator=(const CircleStamps&) = delete;

  // Draws the circle (user coordinates of `cr`) if it is small enough on the device; false
  // when it is not and the caller must draw it as a path.
  bool draw(cairo_t* cr, Vec2 centre, double radius, const Style& style);

  static constexpr double kMaxDeviceRadius = 24;

 private:
  // Exact identity of a stamp: colours as 0xRRGGBBAA with bit 32 set when present, sizes in
  // 1/64 device pixels.
  struct Key {
    std::uint64_t fill = 0, stroke = 0;
    std::uint32_t stroke_width = 0, radius = 0;
    std::uint8_t phase = 0;  // sub-pixel offset, 4 * quarter_x + quarter_y

    bool operator==(const Key& o) const {
      return fill == o.fill && stroke == o.stroke && stroke_width == o.stroke_width &&
             radius == o.radius && phase == o.phase;
    }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  struct Stamp {
    cairo_surface_t* surface = nullptr;
    int offset = 0;  // device pixels from the stamp's corner to the centre's pixel
  };
  Stamp make(double radius, double stroke_width, const Style& style, double fx, double fy);

  std::unordered_map<Key, Stamp, KeyHash> stamps_;
};

}  // namespace fdit::viz
