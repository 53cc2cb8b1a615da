#include "fdit/viz/slice/cairo_output.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fdit/common/output_file.h"
#include "fdit/viz/common/image_budget.h"
#include "fdit/viz/common/png_writer.h"
#include "fdit/viz/slice/cairo_canvas.h"

namespace fdit::viz {
namespace {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void checkStatus(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string(what) + ": " + cairo_status_to_string(status));
  }
}

// Runs `draw` on a fresh context of `surface`, after painting the page white.
void drawOn(cairo_surface_t* surface, double scale, const DrawFunction& draw,
            CairoCanvas::Surface kind = CairoCanvas::Surface::kRaster) {
  ContextPtr cr(cairo_create(surface), &cairo_destroy);
  checkStatus(cairo_status(cr.get()), "cannot draw");
  cairo_scale(cr.get(), scale, scale);
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  CairoCanvas canvas(cr.get(), kind);
  draw(canvas);
  checkStatus(cairo_status(cr.get()), "drawing failed");
}

}  // namespace

void checkRasterSize(PageSize page, double dpi) {
  // Cairo's image surfaces stop at 32767 px a side, and its own message names no size. In
  // memory: the surface's 4 bytes a pixel and the 3 of the RGB copy the PNG is written from.
  constexpr int kMaxSide = 32767;
  constexpr std::uint64_t kBytesPerPixel = 4 + 3;
  const double scale = dpi / 96.0;
  try {
    checkImageBudget(page.width * scale, page.height * scale, kBytesPerPixel, kMaxSide);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) +
                                ": choose a smaller --size or --dpi (or draw SVG or PDF)");
  }
}

RasterImage rasterise(PageSize page, double dpi, const DrawFunction& draw) {
  checkPageSize(page);
  if (!(dpi >= 10) || dpi > 2400) {
    throw std::invalid_argument("DPI must be between 10 and 2400, got " + std::to_string(dpi));
  }
  const double scale = dpi / 96.0;
  RasterImage image;
  image.width = static_cast<int>(std::lround(page.width * scale));
  image.height = static_cast<int>(std::lround(page.height * scale));
  image.dpi = dpi;
  checkRasterSize(page, dpi);
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height),
                     &cairo_surface_destroy);
  checkStatus(cairo_surface_status(surface.get()), "cannot create an image surface");
  drawOn(surface.get(), scale, draw);
  cairo_surface_flush(surface.get());

  // RGB24 keeps each pixel as a native-endian 0x00RRGGBB word.
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  std::uint8_t* to = image.rgb.data();
  for (int y = 0; y < image.height; ++y) {
    const auto* from =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint32_t p = from[x];
      *to++ = static_cast<std::uint8_t>(p >> 16);
      *to++ = static_cast<std::uint8_t>(p >> 8);
      *to++ = static_cast<std::uint8_t>(p);
    }
  }
  return image;
}

void writePng(std::ostream& out, const RasterImage& image) {
  writePngRgb(out, image.width, image.height, image.dpi, [&image](int y) { return image.row(y); });
}

void writePngFile(const std::string& path, PageSize page, double dpi, const DrawFunction& draw) {
  const RasterImage image = rasterise(page, dpi, draw);
  OutputFile file(path);
  writePng(file.stream(), image);
  file.commit();
}

namespace {

cairo_status_t toStream(void* closure, const unsigned char* data, unsigned int length) {
  auto& out = *static_cast<std::ostream*>(closure);
  out.write(reinterpret_cast<const char*>(data), length);
  return out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

void writePdf(std::ostream& out, PageSize page, const DrawFunction& draw) {
  checkPageSize(page);
  constexpr double kPointsPerPx = 72.0 / 96.0;
  SurfacePtr surface(cairo_pdf_surface_create_for_stream(&toStream, &out, page.width * kPointsPerPx,
                                                         page.height * kPointsPerPx),
                     &cairo_surface_destroy);
  checkStatus(cairo_surface_status(surface.get()), "cannot create a PDF surface");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "fdit");
  // An empty date leaves /CreationDate out: no wall clock in the file.
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "");
  drawOn(surface.get(), kPointsPerPx, draw, CairoCanvas::Surface::kVector);
  cairo_surface_finish(surface.get());
  checkStatus(cairo_surface_status(surface.get()), "cannot write the PDF");
}

void writePdfFile(const std::string& path, PageSize page, const DrawFunction& draw) {
  std::ostringstream pdf;  // drawn whole before the file is opened: a failure leaves no file
  writePdf(pdf, page, draw);
  OutputFile file(path);
  file.stream() << pdf.str();
  file.commit();
}

}  // namespace fdit::viz
