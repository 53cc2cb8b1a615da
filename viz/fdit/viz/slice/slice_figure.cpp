#include "fdit/viz/slice/slice_figure.h"

#include "fdit/viz/slice/figure_drawing.h"
#include "fdit/viz/slice/figure_plan.h"
#include "fdit/viz/slice/svg_canvas.h"

namespace fdit::viz {

SliceFigure::SliceFigure(const SliceFrame& frame, const FigureOptions& options)
    : plan_(std::make_unique<FigurePlan>(planFigure(frame, options))) {}

SliceFigure::~SliceFigure() = default;
SliceFigure::SliceFigure(SliceFigure&&) noexcept = default;
SliceFigure& SliceFigure::operator=(SliceFigure&&) noexcept = default;

void SliceFigure::draw(Canvas& canvas) const {
  const FigurePlan& plan = *plan_;
  const Layers& on = plan.options.layers;
  drawPlot(canvas, plan);
  if (on.measures) drawMeasures(canvas, plan);
  if (on.axes) drawAxes(canvas, plan);
  if (on.legend) viz::drawLegend(canvas, plan, plan.legend_items);
  if (on.caption) drawCaption(canvas, plan);
  if (plan.hasBars()) drawDimensionBars(canvas, plan);
}

PageSize SliceFigure::page() const {
  return plan_->options.page;
}
double SliceFigure::margin() const {
  return plan_->pad;
}
const Slice& SliceFigure::slice() const {
  return plan_->slice;
}
const PlaneToPixel& SliceFigure::transform() const {
  return plan_->transform;
}
Vec2 SliceFigure::toPixel(trace::PointView point) const {
  return plan_->toPixel(point);
}
const Rect& SliceFigure::plot() const {
  return plan_->plot;
}
std::optional<PlaneEllipse> SliceFigure::searchSection() const {
  return plan_->search_section;
}
std::optional<PlaneEllipse> SliceFigure::informedSection() const {
  return plan_->informed_section;
}

std::vector<std::optional<SliceFigure::Arrow>> SliceFigure::chargeArrows() const {
  std::vector<std::optional<Arrow>> arrows;
  for (const auto& a : plan_->charge_arrows) {
    arrows.push_back(a ? std::optional<Arrow>(Arrow{a->tail, a->tip}) : std::nullopt);
  }
  return arrows;
}

std::optional<SliceFigure::Arrow> SliceFigure::resultantArrow() const {
  if (!plan_->resultant) return std::nullopt;
  return Arrow{plan_->resultant->tail, plan_->resultant->tip};
}

double SliceFigure::arrowDecades() const {
  return plan_->arrow_decades;
}

std::size_t SliceFigure::legendEntries() const {
  return plan_->legend_items.size();
}

double SliceFigure::legendHeight(double width) const {
  std::vector<LegendItem> items = plan_->legend_items;
  const double font = plan_->sizes.legend_text;
  return flowLegend(items, 0, width, 0, font) * legendRowHeight(font);
}

void SliceFigure::drawLegend(Canvas& canvas, const Rect& block) const {
  std::vector<LegendItem> items = plan_->legend_items;
  const double font = plan_->sizes.legend_text;
  const double height = flowLegend(items, block.x, block.width, 0, font) * legendRowHeight(font);
  const double top = block.y + (block.height - height) / 2;
  for (LegendItem& item : items) {
    item.symbol_centre.y += top;
    item.label_anchor.y += top;
  }
  viz::drawLegend(canvas, *plan_, items);
}

void writeSliceSvg(const SliceFrame& frame, const FigureOptions& options, const std::string& path) {
  const SliceFigure figure(frame, options);
  writeSvgFile(path, figure.page(), [&figure](Canvas& c) { figure.draw(c); });
}

}  // namespace fdit::viz
