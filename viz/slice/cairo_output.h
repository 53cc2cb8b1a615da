#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "slice/canvas.h"

namespace fdit::viz {

// Draws a picture of a given size in px onto a canvas. The same function feeds every output.
using DrawFunction = std::function<void(Canvas&)>;

// The page: width and height in CSS px (1/96 in). A PNG has width * dpi / 96 pixels across,
// so `dpi` sharpens a raster without changing the layout; SVG is resolution-free.
struct PageSize {
  double width = 1200;
  double height = 1200;
};

// SVG with px as its document unit (Cairo's default is pt).
void writeSvg(std::ostream& out, PageSize page, const DrawFunction& draw);
void writeSvgFile(const std::string& path, PageSize page, const DrawFunction& draw);

// An opaque RGB raster, rows top to bottom, 3 bytes a pixel.
struct RasterImage {
  int width = 0, height = 0;
  double dpi = 96;
  std::vector<std::uint8_t> rgb;

  const std::uint8_t* row(int y) const {
    return rgb.data() + static_cast<std::size_t>(y) * width * 3;
  }
};

// Rasterises (Cairo image surface, antialiased) onto white at `dpi`.
RasterImage rasterise(PageSize page, double dpi, const DrawFunction& draw);
void writePng(std::ostream& out, const RasterImage& image);
// rasterise + writePng into a file that appears only when complete (OutputFile).
void writePngFile(const std::string& path, PageSize page, double dpi, const DrawFunction& draw);

}  // namespace fdit::viz
