#include "fdit/viz/slice/cairo_canvas.h"

#include <cairo.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "fdit/viz/slice/circle_stamps.h"

namespace fdit::viz {
namespace {

// One sans face for every figure: DejaVu ships with Debian and has Greek and sub/superscripts.
constexpr const char* kFontFamily = "DejaVu Sans";

void setColour(cairo_t* cr, const Rgba& c) {
  if (c.a >= 1.0) {
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
  } else {
    cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
  }
}

}  // namespace

CairoCanvas::CairoCanvas(cairo_t* cr, Surface surface)
    : cr_(cr), surface_(surface), stamps_(std::make_unique<CircleStamps>()) {
  if (cr_ == nullptr) throw std::invalid_argument("CairoCanvas needs a Cairo context");
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
}

CairoCanvas::~CairoCanvas() = default;

void CairoCanvas::applyStroke(const Stroke& stroke) {
  setColour(cr_, stroke.colour);
  cairo_set_line_width(cr_, stroke.width);
  if (stroke.dash > 0) {
    cairo_set_dash(cr_, &stroke.dash, 1, 0);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_BUTT);
  } else {
    cairo_set_dash(cr_, nullptr, 0, 0);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
  }
}

// Fills and/or strokes the current path.
void CairoCanvas::paint(const Style& style) {
  if (style.fill) {
    setColour(cr_, *style.fill);
    if (style.stroke) {
      cairo_fill_preserve(cr_);
    } else {
      cairo_fill(cr_);
    }
  }
  if (style.stroke) {
    applyStroke(*style.stroke);
    cairo_stroke(cr_);
  }
  cairo_new_path(cr_);
}

void CairoCanvas::line(Vec2 a, Vec2 b, const Stroke& stroke) {
  cairo_move_to(cr_, a.x, a.y);
  cairo_line_to(cr_, b.x, b.y);
  applyStroke(stroke);
  cairo_stroke(cr_);
}

void CairoCanvas::polyline(const std::vector<Vec2>& points, const Stroke& stroke) {
  if (points.size() < 2) return;
  cairo_move_to(cr_, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x, points[i].y);
  applyStroke(stroke);
  cairo_stroke(cr_);
}

void CairoCanvas::segments(const std::vector<Vec2>& endpoints, const Stroke& stroke) {
  // Cairo fills many small paths faster than it strokes one long one. A hairline
  // (up to 2 device px, solid) is filled as its outline, a rectangle reaching half the width
  // past each end, where a round cap would be no wider than a pixel anyway; others are stroked
  // one by one.
  if (surface_ == Surface::kVector) {  // one path of many segments, stroked once
    applyStroke(stroke);
    for (std::size_t i = 0; i + 1 < endpoints.size(); i += 2) {
      cairo_move_to(cr_, endpoints[i].x, endpoints[i].y);
      cairo_line_to(cr_, endpoints[i + 1].x, endpoints[i + 1].y);
    }
    cairo_stroke(cr_);
    return;
  }
  double dx = stroke.width, dy = 0;
  cairo_user_to_device_distance(cr_, &dx, &dy);
  if (std::hypot(dx, dy) > 2 || stroke.dash > 0) {
    applyStroke(stroke);
    for (std::size_t i = 0; i + 1 < endpoints.size(); i += 2) {
      cairo_move_to(cr_, endpoints[i].x, endpoints[i].y);
      cairo_line_to(cr_, endpoints[i + 1].x, endpoints[i + 1].y);
      cairo_stroke(cr_);
    }
    return;
  }
  setColour(cr_, stroke.colour);
  const double half = stroke.width / 2;
  for (std::size_t i = 0; i + 1 < endpoints.size(); i += 2) {
    const Vec2 a = endpoints[i], b = endpoints[i + 1];
    const double length = (b - a).length();
    if (length == 0) continue;
    const Vec2 along = (b - a) * (half / length), side = along.perpendicular();
    const Vec2 from = a - along, to = b + along;
    cairo_move_to(cr_, from.x + side.x, from.y + side.y);
    cairo_line_to(cr_, to.x + side.x, to.y + side.y);
    cairo_line_to(cr_, to.x - side.x, to.y - side.y);
    cairo_line_to(cr_, from.x - side.x, from.y - side.y);
    cairo_close_path(cr_);
    cairo_fill(cr_);
  }
}

void CairoCanvas::polygon(const std::vector<Vec2>& points, const Style& style) {
  if (points.size() < 3) return;
  cairo_move_to(cr_, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x, points[i].y);
  cairo_close_path(cr_);
  paint(style);
}

void CairoCanvas::rect(const Rect& r, const Style& style) {
  cairo_rectangle(cr_, r.x, r.y, r.width, r.height);
  paint(style);
}

void CairoCanvas::circle(Vec2 centre, double radius, const Style& style) {
  if (surface_ == Surface::kRaster && stamps_->draw(cr_, centre, radius, style)) return;
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, centre.x, centre.y, radius, 0, 2 * M_PI);
  cairo_close_path(cr_);
  paint(style);
}

void CairoCanvas::ellipse(Vec2 centre, double rx, double ry, double angle, const Style& style) {
  if (!(rx > 0) || !(ry > 0)) return;
  // The path is built in a scaled frame and stroked in the page frame, so the outline keeps
  // its width all round.
  cairo_save(cr_);
  cairo_translate(cr_, centre.x, centre.y);
  cairo_rotate(cr_, angle);
  cairo_scale(cr_, rx, ry);
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, 0, 0, 1, 0, 2 * M_PI);
  cairo_close_path(cr_);
  cairo_restore(cr_);
  paint(style);
}

void CairoCanvas::arrow(Vec2 tail, Vec2 tip, const ArrowStyle& style) {
  polygon(arrowOutline(tail, tip, style), Style::filled(style.colour));
}

void CairoCanvas::selectFont(const TextStyle& style) {
  cairo_select_font_face(cr_, kFontFamily,
                         style.italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL,
                         style.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, style.size);
}

void CairoCanvas::text(Vec2 anchor, std::string_view utf8, const TextStyle& style) {
  if (utf8.empty()) return;
  const std::string text(utf8);
  selectFont(style);
  cairo_text_extents_t te;
  cairo_text_extents(cr_, text.c_str(), &te);
  cairo_font_extents_t fe;
  cairo_font_extents(cr_, &fe);
  double dx = 0, dy = 0;
  switch (style.h_align) {
    case HAlign::kLeft:
      break;
    case HAlign::kCentre:
      dx = -te.x_advance / 2;
      break;
    case HAlign::kRight:
      dx = -te.x_advance;
      break;
  }
  switch (style.v_align) {
    case VAlign::kBaseline:
      break;
    case VAlign::kTop:
      dy = fe.ascent;
      break;
    case VAlign::kMiddle:
      dy = (fe.ascent - fe.descent) / 2;
      break;
    case VAlign::kBottom:
      dy = -fe.descent;
      break;
  }
  cairo_save(cr_);
  cairo_translate(cr_, anchor.x, anchor.y);
  if (style.rotation != 0) cairo_rotate(cr_, style.rotation);
  cairo_move_to(cr_, dx, dy);
  setColour(cr_, style.colour);
  cairo_show_text(cr_, text.c_str());
  cairo_restore(cr_);
  cairo_new_path(cr_);
}

void CairoCanvas::closeScope(Scope expected, const char* what) {
  if (scopes_.empty() || scopes_.back() != expected) {
    throw std::logic_error(std::string("CairoCanvas::") + what +
                           " does not close the innermost open clip or group");
  }
  scopes_.pop_back();
  cairo_restore(cr_);
}

void CairoCanvas::pushClip(const Rect& r) {
  cairo_save(cr_);
  // A clip on whole device pixels is a plain box for Cairo; a fractional one makes it mask
  // every later fill and stroke, which costs several times more.
  double x0 = r.x, y0 = r.y, x1 = r.right(), y1 = r.bottom();
  cairo_user_to_device(cr_, &x0, &y0);
  cairo_user_to_device(cr_, &x1, &y1);
  cairo_save(cr_);
  cairo_identity_matrix(cr_);
  cairo_rectangle(cr_, std::round(x0), std::round(y0), std::round(x1) - std::round(x0),
                  std::round(y1) - std::round(y0));
  cairo_restore(cr_);
  cairo_clip(cr_);
  scopes_.push_back(Scope::kClip);
}

void CairoCanvas::popClip() {
  closeScope(Scope::kClip, "popClip");
}

// A real Cairo group (push_group) would cost a full-size intermediate surface per layer, so a
// group here only scopes the drawing state.
void CairoCanvas::beginGroup(std::string_view /*name*/) {
  cairo_save(cr_);
  scopes_.push_back(Scope::kGroup);
}

void CairoCanvas::endGroup() {
  closeScope(Scope::kGroup, "endGroup");
}

}  // namespace fdit::viz
