// The measures layer (the paper's Fig. 5): where start and goal are, in numbers, and the sizes
// of walls and their gaps. A "wall" is a column of obstacle sections that share one extent
// along the plot's x axis and stack along its y axis; the free stretches between them are its
// gaps. Nothing here knows which generator made the boxes.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "fdit/viz/slice/figure_drawing.h"

namespace fdit::viz {
namespace {

std::string numberText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::string pointText(const FigurePlan& plan, const std::vector<double>& q) {
  const Vec2 p = plan.slice.project(q);
  return "(" + numberText(p.x) + ", " + numberText(p.y) + ")";
}

// Columns keyed by their x extent, rounded so sections of one wall compare equal.
using ColumnKey = std::pair<long long, long long>;
ColumnKey keyOf(const PlaneBox& b) {
  return {std::llround(b.lower.x * 1e9), std::llround(b.upper.x * 1e9)};
}

// A label beside a marker, on whichever side keeps it inside the plot.
void labelPoint(Canvas& canvas, const FigurePlan& plan, Vec2 at, const std::string& name,
                const std::vector<double>& q, const Rgba& colour) {
  const double size = plan.sizes.tick_text;
  const double gap = 1.6 * plan.sizes.marker;
  const std::string text = name + " " + pointText(plan, q);
  const double width = estimateTextWidth(text, size);
  TextStyle style{size, colour, HAlign::kCentre, VAlign::kBottom};
  style.bold = true;
  Vec2 anchor{at.x, at.y - gap};
  if (anchor.y - 1.2 * size < plan.plot.y) {
    anchor.y = at.y + gap;
    style.v_align = VAlign::kTop;
  }
  if (anchor.x - width / 2 < plan.plot.x + 2) {
    anchor.x = plan.plot.x + 2;
    style.h_align = HAlign::kLeft;
  } else if (anchor.x + width / 2 > plan.plot.right() - 2) {
    anchor.x = plan.plot.right() - 2;
    style.h_align = HAlign::kRight;
  }
  canvas.text(anchor, text, style);
}

void measureColumn(Canvas& canvas, const FigurePlan& plan, std::vector<PlaneBox> pieces) {
  std::sort(pieces.begin(), pieces.end(),
            [](const PlaneBox& a, const PlaneBox& b) { return a.lower.y < b.lower.y; });
  const double size = plan.sizes.tick_text;
  const Stroke ink{palette::kInk, std::max(1.0, plan.sizes.font / 24)};
  const PlaneBox& first = pieces.front();
  // Thickness: inside the lowest piece, turned upright when it does not fit across.
  const std::string thickness = numberText(first.upper.x - first.lower.x);
  const Vec2 low = plan.transform({(first.lower.x + first.upper.x) / 2, first.lower.y});
  const double across = plan.transform({first.upper.x, 0}).x - plan.transform({first.lower.x, 0}).x;
  TextStyle style{size, palette::kInk, HAlign::kCentre, VAlign::kBottom};
  if (estimateTextWidth(thickness, size) > 0.9 * across) {
    style.rotation = -M_PI / 2;
    style.h_align = HAlign::kLeft;
    style.v_align = VAlign::kMiddle;
  }
  canvas.text({low.x, std::min(low.y, plan.plot.bottom()) - 0.4 * size}, thickness, style);

  // Gaps: a bracket across each, and its width to the right of the column.
  TextStyle gap_style{size, palette::kInk, HAlign::kLeft, VAlign::kMiddle};
  for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
    const double from = pieces[i].upper.y, to = pieces[i + 1].lower.y;
    if (!(to > from)) continue;
    const Vec2 a = plan.transform({first.upper.x, from}), b = plan.transform({first.upper.x, to});
    const double tick = 0.35 * size;
    canvas.line({a.x + tick, a.y}, {b.x + tick, b.y}, ink);
    canvas.line({a.x, a.y}, {a.x + 2 * tick, a.y}, ink);
    canvas.line({b.x, b.y}, {b.x + 2 * tick, b.y}, ink);
    canvas.text({a.x + 2.6 * tick, (a.y + b.y) / 2}, numberText(to - from), gap_style);
  }
}

}  // namespace

void drawMeasures(Canvas& canvas, const FigurePlan& plan) {
  const SliceFrame& f = *plan.frame;
  canvas.beginGroup("measures");
  canvas.pushClip(plan.plot);
  std::map<ColumnKey, std::vector<PlaneBox>> columns;
  for (const validity::Box& box : f.obstacles) {
    if (const auto section = boxSection(box.lower, box.upper, plan.slice)) {
      columns[keyOf(*section)].push_back(*section);
    }
  }
  for (auto& [key, pieces] : columns) {
    if (pieces.size() >= 2) measureColumn(canvas, plan, pieces);
  }
  labelPoint(canvas, plan, plan.toPixel(f.start), "Start", f.start, palette::kStart);
  labelPoint(canvas, plan, plan.toPixel(f.goal), "Goal", f.goal, palette::kGoal);
  canvas.popClip();
  canvas.endGroup();
}

}  // namespace fdit::viz
