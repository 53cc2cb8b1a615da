#pragma once

// A 3D query view as a figure: the picture with the 2D figures' caption, legend and per-joint
// bars under it (the same lines, legend layout and bar panels as `fdit render`). The picture
// itself is rasterised by the caller (osmesa/offscreen_view.h, or the inspector's GL view) into
// the block `picture()` says; the annotations draw on any Canvas.
//
//   QueryView view = buildQueryView(scene, frame);
//   QueryFigure figure(frame, view, {1024, 768});
//   RgbImage picture = offscreen.render(view.figure.drawing, camera, sizeOf(figure.picture()));
//   RgbImage page = composeQueryFigure(figure, picture);

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fdit/viz/arm3d/query_view.h"
#include "fdit/viz/common/rgb_image.h"
#include "fdit/viz/slice/canvas.h"
#include "fdit/viz/slice/legend_flow.h"
#include "fdit/viz/slice/slice_geometry.h"

namespace fdit::viz {

// What the legend lists for a query view, each entry with its mark.
struct QueryLegendEntry {
  enum class Symbol { kValid, kInvalid, kNeighbour, kResultant, kSearch, kVertex, kGhost };
  Symbol symbol;
  std::string label;
};
std::vector<QueryLegendEntry> queryLegend(const QueryView& view, bool ghosts);

struct QueryFigureParts {
  bool caption = true, legend = true, bars = true;
};

class QueryFigure {
 public:
  // Lays the page out (std::invalid_argument when it leaves no room for the picture).
  QueryFigure(const SliceFrame& frame, const QueryView& view, PageSize page,
              QueryFigureParts parts = {}, bool ghosts = false);

  PageSize page() const { return page_; }
  const Rect& picture() const { return picture_; }  // px, whole pixels
  const std::vector<std::string>& caption() const { return caption_; }
  const std::vector<QueryLegendEntry>& legend() const { return legend_; }
  // Caption, legend and bars, around (not over) the picture's block.
  void drawAnnotations(Canvas& canvas) const;
  // The legend alone, flowed into `block` (a row of figures draws one for all).
  double legendHeight(double width) const;
  void drawLegend(Canvas& canvas, const Rect& block) const;
  double font() const { return font_; }

 private:
  std::vector<std::string> caption_;
  std::vector<QueryLegendEntry> legend_;
  std::vector<double> resultant_;
  std::optional<std::pair<Ellipsoid, trace::Ellipsoid>> search_;
  PageSize page_;
  double font_ = 12;
  QueryFigureParts parts_;
  Rect picture_, legend_block_, caption_block_, bars_block_;
};

// A 3D picture of anything with caption lines under it (render3d's configurations, paths and
// samples): the block of a `page` the picture gets, and the page composed.
Rect captionedPictureBlock(PageSize page, std::size_t lines);
// The caption lines under that block, on `canvas` (a page of `page`).
void drawCaptionLines(Canvas& canvas, PageSize page, const std::vector<std::string>& lines);
// (query_compose.cpp, which needs Cairo: not in the web build.)
RgbImage composeCaptioned(PageSize page, const RgbImage& picture,
                          const std::vector<std::string>& lines);

// The figure's page with `picture` (the size of figure.picture()) in its place.
RgbImage composeQueryFigure(const QueryFigure& figure, const RgbImage& picture);

// Panels side by side (each its caption and bars, no legend), one legend strip under them all:
// the paper's Fig. 3 layout for the steps of one query.
RgbImage composeQueryRow(const std::vector<const QueryFigure*>& panels,
                         const std::vector<RgbImage>& pictures);

}  // namespace fdit::viz
