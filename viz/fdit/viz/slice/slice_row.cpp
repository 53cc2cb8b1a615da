#include "fdit/viz/slice/slice_row.h"

#include <algorithm>
#include <stdexcept>

#include "fdit/viz/slice/offset_canvas.h"
#include "fdit/viz/slice/svg_canvas.h"

namespace fdit::viz {
namespace {

std::vector<SliceFigure> figuresOf(const std::vector<SliceFrame>& frames,
                                   const FigureOptions& options) {
  std::vector<SliceFigure> figures;
  figures.reserve(frames.size());
  for (const SliceFrame& frame : frames) figures.emplace_back(frame, options);
  return figures;
}

}  // namespace

SliceRow::SliceRow(const std::vector<SliceFrame>& frames, const FigureOptions& options)
    : panel_page_(options.page) {
  if (frames.empty()) throw std::invalid_argument("a row of figures needs at least one frame");
  FigureOptions each = options;
  each.layers.legend = false;
  panels_ = figuresOf(frames, each);
  if (!each.arrow_decades) {
    // The widest range any panel needs, for all, so equal forces draw equally long.
    double decades = 0;
    for (const SliceFigure& p : panels_) decades = std::max(decades, p.arrowDecades());
    if (decades > 0) {
      each.arrow_decades = decades;
      panels_ = figuresOf(frames, each);
    }
  }
  for (std::size_t i = 1; i < panels_.size(); ++i) {
    if (panels_[i].legendEntries() > panels_[legend_source_].legendEntries()) legend_source_ = i;
  }
  const double width = panel_page_.width * static_cast<double>(panels_.size());
  double legend_height = 0;
  if (options.layers.legend && panels_[legend_source_].legendEntries() > 0) {
    const double pad = panels_[legend_source_].margin();
    const double strip = panels_[legend_source_].legendHeight(width - 2 * pad);
    legend_height = strip + pad;
    legend_ = {pad, panel_page_.height, width - 2 * pad, strip};
  }
  page_ = {width, panel_page_.height + legend_height};
  checkPageSize(page_);
}

Vec2 SliceRow::panelOrigin(std::size_t i) const {
  return {panel_page_.width * static_cast<double>(i), 0};
}

void SliceRow::draw(Canvas& canvas) const {
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    canvas.beginGroup("panel");
    OffsetCanvas placed(canvas, panelOrigin(i));
    panels_[i].draw(placed);
    canvas.endGroup();
  }
  if (legend_.height > 0) panels_[legend_source_].drawLegend(canvas, legend_);
}

void writeSliceRowSvg(const std::vector<SliceFrame>& frames, const FigureOptions& options,
                      const std::string& path) {
  const SliceRow row(frames, options);
  writeSvgFile(path, row.page(), [&row](Canvas& c) { row.draw(c); });
}

}  // namespace fdit::viz
