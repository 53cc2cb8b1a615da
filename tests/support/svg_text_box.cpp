#include "support/svg_text_box.h"

#include <cairo.h>

#include <memory>
#include <stdexcept>

namespace fdit::viz::test {

Rect textBox(const SvgText& text) {
  if (text.rotated) throw std::invalid_argument("textBox: a rotated text: " + text.text);
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1), cairo_surface_destroy);
  const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()),
                                                              cairo_destroy);
  cairo_select_font_face(cr.get(), "DejaVu Sans",
                         text.italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL,
                         text.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr.get(), text.size);
  cairo_text_extents_t te;
  cairo_text_extents(cr.get(), text.text.c_str(), &te);
  // As the Cairo canvas aligns: by the advance, the anchor on the baseline.
  double start = text.at.x;
  if (text.anchor == "middle") start -= te.x_advance / 2;
  if (text.anchor == "end") start -= te.x_advance;
  return {start + te.x_bearing, text.at.y + te.y_bearing, te.width, te.height};
}

bool overlaps(const Rect& a, const Rect& b) {
  return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

}  // namespace fdit::viz::test
