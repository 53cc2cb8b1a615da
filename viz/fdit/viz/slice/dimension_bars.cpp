#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fdit/viz/slice/bar_panels.h"
#include "fdit/viz/slice/figure_drawing.h"

namespace fdit::viz {
namespace {

std::string withMax(const std::string& title, double max) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", max);
  return title + " (max " + text + ")";
}

void drawPanel(Canvas& canvas, const Rect& panel, const BarPanel& bars, const BarSizes& sizes,
               const std::vector<std::size_t>& emphasised) {
  const double font = sizes.font;
  const std::size_t n = bars.values.size();
  const Rgba ink = palette::kInk;
  canvas.text({panel.x, panel.y}, bars.title, {sizes.title_text, ink, HAlign::kLeft, VAlign::kTop});
  const Rect area{panel.x, panel.y + 0.95 * font, panel.width, panel.height - 1.75 * font};
  const double slot = area.width / static_cast<double>(n);
  const double base = bars.signed_bars ? area.y + area.height / 2 : area.bottom();
  const double reach = bars.signed_bars ? area.height / 2 : area.height;
  canvas.line({area.x, base}, {area.right(), base}, {ink, std::max(1.0, font / 30)});
  // Labels must not collide: with narrow slots only every second (or fifth) axis is named.
  const double label_font = sizes.label_text;
  const std::size_t every = slot >= 1.6 * label_font ? 1 : slot >= 0.8 * label_font ? 2 : 5;
  for (std::size_t i = 0; i < n; ++i) {
    const bool marked = std::find(emphasised.begin(), emphasised.end(), i) != emphasised.end();
    const double v = std::clamp(bars.values[i], -1.0, 1.0);
    const double height = std::abs(v) * reach;
    const Rect bar{area.x + (static_cast<double>(i) + 0.15) * slot, v >= 0 ? base - height : base,
                   0.7 * slot, height};
    const Style style = marked ? Style::filledOutlined(bars.colour, {ink, std::max(1.0, font / 20)})
                               : Style::filled(mix(bars.colour, {1, 1, 1}, 0.35));
    if (height > 0) canvas.rect(bar, style);
    if (i % every == 0 || marked) {
      TextStyle label{label_font, ink, HAlign::kCentre, VAlign::kTop};
      label.bold = marked;
      canvas.text({area.x + (static_cast<double>(i) + 0.5) * slot, area.bottom() + 0.15 * font},
                  std::to_string(i), label);
    }
  }
}

}  // namespace

BarPanel searchExtentBars(const Ellipsoid& search, const trace::Ellipsoid& record) {
  BarPanel extent;
  extent.colour = palette::kSearchEllipse;
  const std::size_t n = search.dimension();
  double widest = 0;
  for (std::size_t i = 0; i < n; ++i) widest = std::max(widest, search.halfExtent(i));
  for (std::size_t i = 0; i < n; ++i) extent.values.push_back(search.halfExtent(i) / widest);
  extent.title = withMax(record.model == "axis" ? "ellipse semi-axes \u03C1\u00B7v per axis"
                                                : "ellipse half-extent per axis",
                         widest);
  return extent;
}

BarPanel resultantBars(const std::vector<double>& resultant) {
  BarPanel force;
  force.colour = palette::kResultantForce;
  force.signed_bars = true;
  double strongest = 0;
  for (double c : resultant) strongest = std::max(strongest, std::abs(c));
  for (double c : resultant) force.values.push_back(strongest > 0 ? c / strongest : 0);
  force.title = "resultant force per axis / max |F\u1D62|";
  return force;
}

void drawBarPanels(Canvas& canvas, const Rect& block, const std::vector<BarPanel>& panels,
                   const BarSizes& sizes, const std::vector<std::size_t>& emphasised) {
  std::vector<const BarPanel*> shown;
  for (const BarPanel& p : panels) {
    if (!p.values.empty()) shown.push_back(&p);
  }
  if (shown.empty()) return;
  const double gap = 1.5 * sizes.font;
  const double count = static_cast<double>(panels.size());
  const double width = (block.width - gap * (count - 1)) / count;
  canvas.beginGroup("dimension_bars");
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const Rect panel{block.x + static_cast<double>(k) * (width + gap), block.y, width,
                     block.height};
    drawPanel(canvas, panel, *shown[k], sizes, emphasised);
  }
  canvas.endGroup();
}

void drawDimensionBars(Canvas& canvas, const FigurePlan& plan) {
  const trace::RefinementStep& step = *plan.step;
  const BarSizes sizes{plan.sizes.font, plan.sizes.bar_title_text, plan.sizes.bar_label_text};
  drawBarPanels(canvas, plan.bars,
                {searchExtentBars(*plan.search, step.ellipsoid), resultantBars(step.resultant)},
                sizes, {plan.slice.axis_x, plan.slice.axis_y});
}

}  // namespace fdit::viz
