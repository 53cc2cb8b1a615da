#pragma once

// The 2D slice figure: one moment of a run (a SliceFrame) drawn on a slice of R^n. Build it
// once, then draw it on any Canvas, or write it straight to SVG or PNG:
//
//   SliceFrame frame = ...;              // from a trace replay, or by hand
//   FigureOptions options;               // page size, axes, slab, zoom, layers, arrow scale
//   writeSliceSvg(frame, options, "step.svg");
//   writeSlicePng(frame, options, "step.png", 192);   // 2x pixels, same layout
//   writeSlicePdf(frame, options, "step.pdf");        // vector, for a paper
//
// or SliceFigure(frame, options).draw(canvas) for a backend of one's own.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdit/viz/slice/canvas.h"
#include "fdit/viz/slice/figure_options.h"
#include "fdit/viz/slice/plane_to_pixel.h"
#include "fdit/viz/slice/slice_frame.h"
#include "fdit/viz/slice/slice_geometry.h"

namespace fdit::viz {

struct FigurePlan;

class SliceFigure {
 public:
  // Validates frame and options (std::invalid_argument) and lays the figure out. `frame` must
  // outlive the figure.
  SliceFigure(const SliceFrame& frame, const FigureOptions& options = {});
  ~SliceFigure();
  SliceFigure(SliceFigure&&) noexcept;
  SliceFigure& operator=(SliceFigure&&) noexcept;

  void draw(Canvas& canvas) const;
  PageSize page() const;
  double margin() const;  // px around the page's blocks

  // Where things are, in the canvas's px: for tests, and for a live view mapping the mouse.
  const Slice& slice() const;
  const PlaneToPixel& transform() const;
  Vec2 toPixel(trace::PointView point) const;
  Vec2 toPixel(const std::vector<double>& point) const { return toPixel(trace::PointView(point)); }
  const Rect& plot() const;
  // The cross-section of the shown step's ellipsoid, in plane coordinates.
  std::optional<PlaneEllipse> searchSection() const;
  std::optional<PlaneEllipse> informedSection() const;
  struct Arrow {
    Vec2 tail, tip;
  };
  // Per charge of the shown step (nothing where no arrow is drawn), and the resultant.
  std::vector<std::optional<Arrow>> chargeArrows() const;
  std::optional<Arrow> resultantArrow() const;
  // The log arrow scale's range in use: the one given, else the decades the step's charges
  // span (0 without a query step).
  double arrowDecades() const;

  // The legend on its own, for a row of figures that shares one: the entries it lists (what
  // the plot shows, whether or not the legend layer is on), the height it takes flowed into a
  // block `width` px wide, and drawing it centred in `block`.
  std::size_t legendEntries() const;
  double legendHeight(double width) const;
  void drawLegend(Canvas& canvas, const Rect& block) const;

 private:
  std::unique_ptr<FigurePlan> plan_;
};

void writeSliceSvg(const SliceFrame& frame, const FigureOptions& options, const std::string& path);
// `dpi` 96 gives one pixel per px of the page.
void writeSlicePng(const SliceFrame& frame, const FigureOptions& options, const std::string& path,
                   double dpi = 96);
void writeSlicePdf(const SliceFrame& frame, const FigureOptions& options, const std::string& path);

}  // namespace fdit::viz
