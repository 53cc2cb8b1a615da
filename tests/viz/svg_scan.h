#pragma once

// Reads back what Cairo 1.16's SVG surface writes: every drawn primitive is one <path
// style="..." d="..."/> in the document body (glyphs and clip paths live in <defs>), with its
// colours as rgb(r%,g%,b%) in the style. Enough to count marks and measure shapes; not a
// general SVG parser.

#include <optional>
#include <string>
#include <vector>

#include "palette.h"
#include "slice/vec2.h"

namespace fdit::viz::test {

struct SvgPath {
  std::optional<Rgba> fill, stroke;
  double stroke_width = 0;
  std::string commands;        // the command letters in order, e.g. "MCCZ"
  std::vector<Vec2> points;    // every coordinate pair, in order (control points included)
  std::vector<Vec2> on_curve;  // the end point of each segment, with bezier midpoints added
};

struct SvgDocument {
  std::string width, height;   // attributes of <svg>, e.g. "1200px"
  std::vector<SvgPath> paths;  // body paths, in drawing order
};

SvgDocument scanSvg(const std::string& text);

bool sameColour(const Rgba& a, const Rgba& b, double tolerance = 0.004);
// A closed path of cubic curves only: how Cairo writes a circle or an ellipse.
bool isCurveLoop(const SvgPath& p);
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
