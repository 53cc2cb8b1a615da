#include "fdit/viz/slice/circle_stamps.h"

#include <cairo.h>

#include <cmath>

namespace fdit::viz {
namespace {

std::uint64_t colourBits(const Rgba& c) {
  return (1ULL << 32) | (static_cast<std::uint64_t>(c.hex()) << 8) |
         static_cast<std::uint64_t>(std::lround(c.a * 255));
}

std::uint32_t sixtyFourths(double px) {
  return static_cast<std::uint32_t>(std::lround(px * 64));
}

void setColour(cairo_t* cr, const Rgba& c) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

}  // namespace

std::size_t CircleStamps::KeyHash::operator()(const Key& k) const {
  std::size_t h = std::hash<std::uint64_t>()(k.fill);
  for (std::uint64_t part :
       {k.stroke, std::uint64_t{k.stroke_width}, std::uint64_t{k.radius}, std::uint64_t{k.phase}}) {
    h ^= std::hash<std::uint64_t>()(part) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  }
  return h;
}

CircleStamps::~CircleStamps() {
  for (auto& [key, stamp] : stamps_) cairo_surface_destroy(stamp.surface);
}

CircleStamps::Stamp CircleStamps::make(double radius, double stroke_width, const Style& style,
                                       double fx, double fy) {
  Stamp stamp;
  stamp.offset = static_cast<int>(std::ceil(radius + stroke_width / 2)) + 2;
  const int size = 2 * stamp.offset + 1;
  stamp.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, size, size);
  cairo_t* cr = cairo_create(stamp.surface);
  cairo_arc(cr, stamp.offset + fx, stamp.offset + fy, radius, 0, 2 * M_PI);
  cairo_close_path(cr);
  if (style.fill) {
    setColour(cr, *style.fill);
    cairo_fill_preserve(cr);
  }
  if (style.stroke) {
    setColour(cr, style.stroke->colour);
    cairo_set_line_width(cr, stroke_width);
    cairo_stroke_preserve(cr);
  }
  cairo_destroy(cr);
  return stamp;
}

bool CircleStamps::draw(cairo_t* cr, Vec2 centre, double radius, const Style& style) {
  if (style.stroke && style.stroke->dash > 0) return false;
  // The device scale (a PNG's DPI); figures never rotate or skew the page.
  double sx = 1, sy = 0;
  cairo_user_to_device_distance(cr, &sx, &sy);
  const double scale = std::hypot(sx, sy);
  const double device_radius = radius * scale;
  const double device_stroke = style.stroke ? style.stroke->width * scale : 0;
  if (device_radius > kMaxDeviceRadius || device_radius <= 0) return false;

  double x = centre.x, y = centre.y;
  cairo_user_to_device(cr, &x, &y);
  const double qx = std::round(x * 4) / 4, qy = std::round(y * 4) / 4;
  const double px = std::floor(qx), py = std::floor(qy);
  const double fx = qx - px, fy = qy - py;

  Key key;
  key.fill = style.fill ? colourBits(*style.fill) : 0;
  key.stroke = style.stroke ? colourBits(style.stroke->colour) : 0;
  key.stroke_width = sixtyFourths(device_stroke);
  key.radius = sixtyFourths(device_radius);
  key.phase = static_cast<std::uint8_t>(static_cast<int>(fx * 4) * 4 + static_cast<int>(fy * 4));
  auto found = stamps_.find(key);
  if (found == stamps_.end()) {
    found = stamps_.emplace(key, make(device_radius, device_stroke, style, fx, fy)).first;
  }
  const Stamp& stamp = found->second;
  cairo_save(cr);
  cairo_identity_matrix(cr);
  cairo_set_source_surface(cr, stamp.surface, px - stamp.offset, py - stamp.offset);
  cairo_paint(cr);
  cairo_restore(cr);
  return true;
}

}  // namespace fdit::viz
