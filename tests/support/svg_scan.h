#pragma once

// Reads back what SvgCanvas writes: one element per drawn primitive (<circle>, <ellipse>,
// <polygon>, <polyline>, <line>, <path>, <rect>) with its colours as attributes, <text>
// elements, and layers as <g class="...">. Enough to count marks, measure shapes and read
// captions; not a general SVG parser.

#include <optional>
#include <string>
#include <vector>

#include "fdit/viz/common/palette.h"
#include "fdit/viz/slice/vec2.h"

namespace fdit::viz::test {

struct SvgPath {
  std::string element;  // "circle", "ellipse", "polygon", "polyline", "line", "path", "rect"
  std::optional<Rgba> fill, stroke;
  double stroke_width = 0;
  double dash = 0;             // stroke-dasharray's length; 0: solid
  std::string commands;        // as path letters: a polygon "MLL...Z", a line "ML", a rect "MLLLZ"
  std::vector<Vec2> points;    // the vertices, in order
  std::vector<Vec2> on_curve;  // circle and ellipse: points along the outline
  Vec2 centre;                 // circle and ellipse
  double rx = 0, ry = 0;       // (a circle: both its radius)
  double angle = 0;            // ellipse: radians, clockwise on the page
};

struct SvgText {
  std::string text;  // unescaped
  Vec2 at;           // on the baseline
  double size = 0;
  std::optional<Rgba> fill;
  std::string anchor = "start";  // text-anchor: "start", "middle" or "end"
  bool bold = false, italic = false;
  bool rotated = false;  // it has a transform
};

struct SvgDocument {
  std::string width, height;   // attributes of <svg>, e.g. "1200px"
  std::vector<SvgPath> paths;  // drawn elements in order (the page's white backdrop left out)
  std::vector<SvgText> texts;
  std::vector<std::string> groups;  // class names of the <g> layers, in order
};

SvgDocument scanSvg(const std::string& text);

bool sameColour(const Rgba& a, const Rgba& b, double tolerance = 0.004);
// A circle or an ellipse.
bool isRound(const SvgPath& p);
// A closed polygon of `corners` straight edges (an arrow is 7).
bool isPolygon(const SvgPath& p, std::size_t corners);

std::size_t countFilled(const SvgDocument& doc, const Rgba& colour, bool (*shape)(const SvgPath&));

// The ellipse through points (least-squares conic): centre, semi-axes (major first) and the
// major axis's angle on the page, in (-pi/2, pi/2].
struct FittedEllipse {
  Vec2 centre;
  double semi_major = 0, semi_minor = 0, angle = 0;
};
FittedEllipse fitEllipse(const std::vector<Vec2>& points);

}  // namespace fdit::viz::test
