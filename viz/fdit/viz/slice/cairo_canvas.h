#pragma once

#include <memory>
#include <vector>

#include "fdit/viz/slice/canvas.h"

typedef struct _cairo cairo_t;

namespace fdit::viz {

class CircleStamps;

// Canvas on a Cairo surface: an image (the PNG backend) or a PDF page (SVG has its own,
// svg_canvas.h). On an image, small circles are stamped from a cache (CircleStamps) and a layer
// of hairline segments is filled as thin rectangles: each looks the same as a path and is
// several times faster. On a vector surface everything stays a path, so a PDF scales cleanly.
class CairoCanvas final : public Canvas {
 public:
  enum class Surface { kRaster, kVector };
  // Does not take ownership; `cr` must outlive the canvas.
  explicit CairoCanvas(cairo_t* cr, Surface surface = Surface::kRaster);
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
  Surface surface_;
  std::unique_ptr<CircleStamps> stamps_;
  std::vector<Scope> scopes_;
};

}  // namespace fdit::viz
