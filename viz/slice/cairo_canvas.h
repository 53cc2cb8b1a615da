#pragma once

#include <memory>
#include <vector>

#include "slice/canvas.h"

typedef struct _cairo cairo_t;

namespace fdit::viz {

class CircleStamps;

// What a Cairo context draws onto. On a vector surface each primitive is one Cairo path and
// one fill or stroke, so in SVG each is one element (Cairo 1.16 writes <path>, and has no
// element ids or tags: groups only scope the drawing state), except `segments`, one element
// for the lot. On a raster, small circles are stamped from a cache (CircleStamps) and segments
// are stroked one by one: each looks the same and is several times faster.
enum class CairoTarget { kVector, kRaster };

// Canvas on a Cairo context: one backend for every Cairo surface (SVG, image).
class CairoCanvas final : public Canvas {
 public:
  // Does not take ownership; `cr` must outlive the canvas.
  CairoCanvas(cairo_t* cr, CairoTarget target);
  ~CairoCanvas() override;

  void line(Vec2 a, Vec2 b, const Stroke& stroke) override;
  void polyline(const std::vector<Vec2>& points, const Stroke& stroke) override;
  void segments(const std::vector<Vec2>& endpoints, const Stroke& stroke) override;
  void polygon(const std::vector<Vec2>& points, const Style& style) override;
  void rect(const Rect& r, const Style& style) override;
  void circle(Vec2 centre, double radius, const Style& style) override;
  void ellipse(Vec2 centre, double rx, double ry, double angle, const Style& style) override;
  void arrow(Vec2 tail, Vec2 tip, const ArrowStyle& style) override;
  void text(Vec2 anchor, std::string_view utf8, const TextStyle& style) override;
  void pushClip(const Rect& r) override;
  void popClip() override;
  void beginGroup(std::string_view name) override;
  void endGroup() override;

 private:
  void selectFont(const TextStyle& style);
  void paint(const Style& style);
  void applyStroke(const Stroke& stroke);

  enum class Scope { kClip, kGroup };
  // Each clip and group is a cairo_save; they must close in the order they opened.
  void closeScope(Scope expected, const char* what);

  cairo_t* cr_;
  std::unique_ptr<CircleStamps> stamps_;  // raster targets only
  std::vector<Scope> scopes_;
};

}  // namespace fdit::viz
