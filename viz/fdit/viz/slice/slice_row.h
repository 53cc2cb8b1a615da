#pragma once

// Frames side by side on one page over one legend strip: the paper's Fig. 3 layout, for the
// refinement steps of one query (or any frames worth comparing). Each panel is a SliceFigure
// of `options.page` with its own plot, axes and caption; all are drawn on one arrow scale, so
// an arrow's length means the same in every panel, and the strip lists what any panel shows.
//
//   std::vector<SliceFrame> steps = ...;   // one frame per step of a query
//   FigureOptions options;                  // options.page is one panel's size
//   options.zoom = Zoom::kSteps;            // the same window in every panel
//   writeSliceRowPng(steps, options, "fig3.png");

#include <string>
#include <vector>

#include "fdit/viz/slice/slice_figure.h"

namespace fdit::viz {

class SliceRow {
 public:
  // std::invalid_argument for no frames, or as SliceFigure's. `frames` must outlive the row.
  SliceRow(const std::vector<SliceFrame>& frames, const FigureOptions& options);

  void draw(Canvas& canvas) const;
  PageSize page() const { return page_; }

  std::size_t panelCount() const { return panels_.size(); }
  const SliceFigure& panel(std::size_t i) const { return panels_.at(i); }
  // Where panel i's own (0, 0) lies on the page.
  Vec2 panelOrigin(std::size_t i) const;
  // The shared legend's block (zero height with the legend layer off).
  const Rect& legend() const { return legend_; }

 private:
  std::vector<SliceFigure> panels_;
  std::size_t legend_source_ = 0;  // the panel whose entries the strip lists
  PageSize panel_page_, page_;
  Rect legend_;
};

void writeSliceRowSvg(const std::vector<SliceFrame>& frames, const FigureOptions& options,
                      const std::string& path);
// `dpi` 96 gives one pixel per px of the page.
void writeSliceRowPng(const std::vector<SliceFrame>& frames, const FigureOptions& options,
                      const std::string& path, double dpi = 96);
void writeSliceRowPdf(const std::vector<SliceFrame>& frames, const FigureOptions& options,
                      const std::string& path);

}  // namespace fdit::viz
