#include "fdit/viz/slice/offset_canvas.h"

namespace fdit::viz {

std::vector<Vec2> OffsetCanvas::shifted(const std::vector<Vec2>& points) const {
  std::vector<Vec2> out;
  out.reserve(points.size());
  for (const Vec2& p : points) out.push_back(p + offset_);
  return out;
}

void OffsetCanvas::line(Vec2 a, Vec2 b, const Stroke& stroke) {
  target_.line(a + offset_, b + offset_, stroke);
}
void OffsetCanvas::polyline(const std::vector<Vec2>& points, const Stroke& stroke) {
  target_.polyline(shifted(points), stroke);
}
void OffsetCanvas::segments(const std::vector<Vec2>& endpoints, const Stroke& stroke) {
  target_.segments(shifted(endpoints), stroke);
}
void OffsetCanvas::polygon(const std::vector<Vec2>& points, const Style& style) {
  target_.polygon(shifted(points), style);
}
void OffsetCanvas::rect(const Rect& r, const Style& style) {
  target_.rect(shifted(r), style);
}
void OffsetCanvas::circle(Vec2 centre, double radius, const Style& style) {
  target_.circle(centre + offset_, radius, style);
}
void OffsetCanvas::dots(const std::vector<Dot>& dots, double radius) {
  std::vector<Dot> moved = dots;
  for (Dot& d : moved) d.centre = d.centre + offset_;
  target_.dots(moved, radius);
}
void OffsetCanvas::ellipse(Vec2 centre, double rx, double ry, double angle, const Style& style) {
  target_.ellipse(centre + offset_, rx, ry, angle, style);
}
void OffsetCanvas::arrow(Vec2 tail, Vec2 tip, const ArrowStyle& style) {
  target_.arrow(tail + offset_, tip + offset_, style);
}
void OffsetCanvas::text(Vec2 anchor, std::string_view utf8, const TextStyle& style) {
  target_.text(anchor + offset_, utf8, style);
}
void OffsetCanvas::pushClip(const Rect& r) {
  target_.pushClip(shifted(r));
}
void OffsetCanvas::popClip() {
  target_.popClip();
}
void OffsetCanvas::beginGroup(std::string_view name) {
  target_.beginGroup(name);
}
void OffsetCanvas::endGroup() {
  target_.endGroup();
}

}  // namespace fdit::viz
