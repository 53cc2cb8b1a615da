#pragma once

// SVG written directly, one element per primitive: <circle> for a circle, <ellipse>,
// <polygon> (an arrow is one with 7 corners), <polyline>, <line>, one <path> for a layer of
// segments, <rect>, <text>. Each layer is a <g class="...">, each clip a <clipPath>. Cairo's
// SVG surface wrote every coordinate through printf and took twice the 10 ms budget for a busy
// frame; this writes them with to_chars at 1/100 px. Text stays text (DejaVu Sans, placed with
// its metrics), so the file is small and searchable and a viewer without the font uses its
// sans-serif.

#include <ostream>
#include <string>
#include <vector>

#include "fdit/viz/slice/canvas.h"

namespace fdit::viz {

class SvgCanvas final : public Canvas {
 public:
  // Appends the document's elements to `out`; begin() and end() write its head and tail.
  explicit SvgCanvas(std::string& out);

  void begin(PageSize page);
  void end();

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
  void number(double v);
  void attribute(const char* name, double v);
  void points(const std::vector<Vec2>& ps);
  void paint(const Style& style);
  void stroke(const Stroke& s);
  void colour(const char* name, const Rgba& c);

  enum class Scope { kClip, kGroup };
  void close(Scope expected, const char* what);

  std::string& out_;
  std::vector<Scope> scopes_;
  int clips_ = 0;
};

// SVG in px (viewBox = the page), white behind everything, as the PNG.
void writeSvg(std::ostream& out, PageSize page, const DrawFunction& draw);
// Into a file that appears only when complete (OutputFile).
void writeSvgFile(const std::string& path, PageSize page, const DrawFunction& draw);

}  // namespace fdit::viz
