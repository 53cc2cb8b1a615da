// The 3D figures' pages as images: annotations rasterised (Cairo) with the GL picture pasted
// in. A file of its own, apart from the layout (query_figure.cpp), so the web inspector, which
// draws the annotations itself and has no Cairo, leaves it out.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fdit/viz/arm3d/query_figure.h"
#include "fdit/viz/slice/cairo_output.h"
#include "fdit/viz/slice/offset_canvas.h"

namespace fdit::viz {
namespace {

void paste(RasterImage& page, const Rect& at, const RgbImage& picture) {
  const int x0 = static_cast<int>(std::lround(at.x)), y0 = static_cast<int>(std::lround(at.y));
  for (int y = 0; y < picture.height; ++y) {
    const int py = y0 + y;
    if (py < 0 || py >= page.height) continue;
    for (int x = 0; x < picture.width; ++x) {
      const int px = x0 + x;
      if (px < 0 || px >= page.width) continue;
      std::copy_n(picture.row(y) + 3 * x, 3,
                  page.rgb.data() + 3 * (static_cast<std::size_t>(py) * page.width + px));
    }
  }
}

RgbImage toRgb(RasterImage page) {
  RgbImage out;
  out.width = page.width;
  out.height = page.height;
  out.rgb = std::move(page.rgb);
  return out;
}

}  // namespace

RgbImage composeCaptioned(PageSize page, const RgbImage& picture,
                          const std::vector<std::string>& lines) {
  RasterImage out =
      rasterise(page, 96, [&](Canvas& canvas) { drawCaptionLines(canvas, page, lines); });
  paste(out, captionedPictureBlock(page, lines.size()), picture);
  return toRgb(std::move(out));
}

RgbImage composeQueryFigure(const QueryFigure& figure, const RgbImage& picture) {
  RasterImage page =
      rasterise(figure.page(), 96, [&figure](Canvas& canvas) { figure.drawAnnotations(canvas); });
  paste(page, figure.picture(), picture);
  return toRgb(std::move(page));
}

RgbImage composeQueryRow(const std::vector<const QueryFigure*>& panels,
                         const std::vector<RgbImage>& pictures) {
  if (panels.empty() || panels.size() != pictures.size()) {
    throw std::invalid_argument("a row needs one picture per panel");
  }
  const PageSize one = panels.front()->page();
  const double font = panels.front()->font();
  const double width = one.width * static_cast<double>(panels.size());
  const double pad = 0.6 * font;
  const double legend = panels.front()->legendHeight(width - 2 * pad);
  const PageSize page{width, one.height + legend + 2 * pad};
  RasterImage out = rasterise(page, 96, [&](Canvas& canvas) {
    for (std::size_t i = 0; i < panels.size(); ++i) {
      OffsetCanvas column(canvas, {one.width * static_cast<double>(i), 0});
      panels[i]->drawAnnotations(column);
    }
    panels.front()->drawLegend(canvas, {pad, one.height + pad, width - 2 * pad, legend});
  });
  for (std::size_t i = 0; i < panels.size(); ++i) {
    Rect at = panels[i]->picture();
    at.x += one.width * static_cast<double>(i);
    paste(out, at, pictures[i]);
  }
  return toRgb(std::move(out));
}

}  // namespace fdit::viz
