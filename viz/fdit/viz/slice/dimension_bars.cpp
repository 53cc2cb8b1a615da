#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fdit/viz/slice/figure_drawing.h"

namespace fdit::viz {
namespace {

struct BarPanel {
  std::string title;
  std::vector<double> values;  // in [-1, 1]; `signed_bars` puts 0 mid-height
  bool signed_bars = false;
  Rgba colour;
};

std::string withMax(const std::string& title, double max) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", max);
  return title + " (max " + text + ")";
}

void drawPanel(Canvas& canvas, const FigurePlan& plan, const Rect& panel, const BarPanel& bars) {
  const double font = plan.sizes.font;
  const std::size_t n = bars.values.size();
  const Rgba ink = palette::kInk;
  canvas.text({panel.x, panel.y}, bars.title,
              {plan.sizes.bar_title_text, ink, HAlign::kLeft, VAlign::kTop});
  const Rect area{panel.x, panel.y + 0.95 * font, panel.width, panel.height - 1.75 * font};
  const double slot = area.width / static_cast<double>(n);
  const double base = bars.signed_bars ? area.y + area.height / 2 : area.bottom();
  const double reach = bars.signed_bars ? area.height / 2 : area.height;
  canvas.line({area.x, base}, {area.right(), base}, {ink, std::max(1.0, font / 30)});
  // Labels must not collide: with narrow slots only every second (or fifth) axis is named.
  const double label_font = plan.sizes.bar_label_text;
  const std::size_t every = slot >= 1.6 * label_font ? 1 : slot >= 0.8 * label_font ? 2 : 5;
  for (std::size_t i = 0; i < n; ++i) {
    const bool in_slice = i == plan.slice.axis_x || i == plan.slice.axis_y;
    const double v = std::clamp(bars.values[i], -1.0, 1.0);
    const double height = std::abs(v) * reach;
    const Rect bar{area.x + (static_cast<double>(i) + 0.15) * slot, v >= 0 ? base - height : base,
                   0.7 * slot, height};
    // The slice's own axes are drawn dark-rimmed: those are the two the plot shows.
    const Style style = in_slice
                            ? Style::filledOutlined(bars.colour, {ink, std::max(1.0, font / 20)})
                            : Style::filled(mix(bars.colour, {1, 1, 1}, 0.35));
    if (height > 0) canvas.rect(bar, style);
    if (i % every == 0 || in_slice) {
      TextStyle label{label_font, ink, HAlign::kCentre, VAlign::kTop};
      label.bold = in_slice;
      canvas.text({area.x + (static_cast<double>(i) + 0.5) * slot, area.bottom() + 0.15 * font},
                  std::to_string(i), label);
    }
  }
}

}  // namespace

void drawDimensionBars(Canvas& canvas, const FigurePlan& plan) {
  const std::size_t n = plan.frame->dimension();
  const trace::RefinementStep& step = *plan.step;
  const double gap = 1.5 * plan.sizes.font;
  const Rect& all = plan.bars;
  const double half = (all.width - gap) / 2;

  BarPanel extent;
  extent.colour = palette::kSearchEllipse;
  double widest = 0;
  for (std::size_t i = 0; i < n; ++i) widest = std::max(widest, plan.search->halfExtent(i));
  for (std::size_t i = 0; i < n; ++i) extent.values.push_back(plan.search->halfExtent(i) / widest);
  extent.title = withMax(step.ellipsoid.model == "axis" ? "ellipse semi-axes \u03C1\u00B7v per axis"
                                                        : "ellipse half-extent per axis",
                         widest);

  BarPanel force;
  force.colour = palette::kResultantForce;
  force.signed_bars = true;
  double strongest = 0;
  for (double c : step.resultant) strongest = std::max(strongest, std::abs(c));
  for (double c : step.resultant) force.values.push_back(strongest > 0 ? c / strongest : 0);
  force.title = "resultant force per axis / max |F\u1D62|";

  canvas.beginGroup("dimension_bars");
  drawPanel(canvas, plan, {all.x, all.y, half, all.height}, extent);
  if (!force.values.empty())
    drawPanel(canvas, plan, {all.x + half + gap, all.y, half, all.height}, force);
  canvas.endGroup();
}

}  // namespace fdit::viz
