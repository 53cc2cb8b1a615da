#pragma once

#include "fdit/viz/slice/canvas.h"

namespace fdit::viz {

// Draws onto another canvas shifted by `offset` px, so a figure laid out at the origin can be
// placed anywhere on a larger page (the panels of a row) with any backend.
class OffsetCanvas final : public Canvas {
 public:
  OffsetCanvas(Canvas& target, Vec2 offset) : target_(target), offset_(offset) {}

  void line(Vec2 a, Vec2 b, const Stroke& stroke) override;
  void polyline(const std::vector<Vec2>& points, const Stroke& stroke) override;
  void segments(const std::vector<Vec2>& endpoints, const Stroke& stroke) override;
  void polygon(const std::vector<Vec2>& points, const Style& style) override;
  void rect(const Rect& r, const Style& style) override;
  void circle(Vec2 centre, double radius, const Style& style) override;
  void dots(const std::vector<Dot>& dots, double radius) override;
  void ellipse(Vec2 centre, double rx, double ry, double angle, const Style& style) override;
  void arrow(Vec2 tail, Vec2 tip, const ArrowStyle& style) override;
  void text(Vec2 anchor, std::string_view utf8, const TextStyle& style) override;
  void pushClip(const Rect& r) override;
  void popClip() override;
  void beginGroup(std::string_view name) override;
  void endGroup() override;

 private:
  std::vector<Vec2> shifted(const std::vector<Vec2>& points) const;
  Rect shifted(const Rect& r) const {
    return {r.x + offset_.x, r.y + offset_.y, r.width, r.height};
  }

  Canvas& target_;
  Vec2 offset_;
};

}  // namespace fdit::viz
