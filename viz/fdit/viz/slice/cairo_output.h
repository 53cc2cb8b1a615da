#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "fdit/viz/slice/canvas.h"

namespace fdit::viz {

// An opaque RGB raster, rows top to bottom, 3 bytes a pixel.
struct RasterImage {
  int width = 0, height = 0;
  double dpi = 96;
  std::vector<std::uint8_t> rgb;

  const std::uint8_t* row(int y) const {
    return rgb.data() + static_cast<std::size_t>(y) * width * 3;
  }
};

// Throws std::invalid_argument when a `page` at `dpi` is more pixels than a raster is drawn
// with (Cairo's 32767 a side, the image memory limit): what rasterise checks first, and what
// a command checks before it reads anything.
void checkRasterSize(PageSize page, double dpi);

// Rasterises (Cairo image surface, antialiased) onto white at `dpi`.
RasterImage rasterise(PageSize page, double dpi, const DrawFunction& draw);
void writePng(std::ostream& out, const RasterImage& image);
// rasterise + writePng into a file that appears only when complete (OutputFile).
void writePngFile(const std::string& path, PageSize page, double dpi, const DrawFunction& draw);

// One PDF page of vector paths and text (Cairo's PDF surface, fonts embedded as subsets), the
// page px at 96 a inch: an 800 px wide figure is 600 pt wide, as a PNG of it at 96 dpi is. The
// document carries no creation date, so the same figure gives the same bytes.
void writePdf(std::ostream& out, PageSize page, const DrawFunction& draw);
void writePdfFile(const std::string& path, PageSize page, const DrawFunction& draw);

}  // namespace fdit::viz
