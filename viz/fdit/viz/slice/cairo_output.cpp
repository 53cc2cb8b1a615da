#include "fdit/viz/slice/cairo_output.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fdit/common/fresh_buffer.h"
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

namespace {

// The surface draws into `pixels`, ours (fresh_buffer.h: its pages come in one call, not one
// fault each), which outlives it.
struct Drawn {
  FreshBuffer pixels;
  SurfacePtr surface{nullptr, &cairo_surface_destroy};
  int width = 0, height = 0;
};

// The page drawn at `dpi` on a Cairo RGB24 image surface, after every check.
Drawn drawRaster(PageSize page, double dpi, const DrawFunction& draw) {
  checkPageSize(page);
  if (!(dpi >= 10) || dpi > 2400) {
    throw std::invalid_argument("DPI must be between 10 and 2400, got " + std::to_string(dpi));
  }
  const double scale = dpi / 96.0;
  Drawn d;
  d.width = static_cast<int>(std::lround(page.width * scale));
  d.height = static_cast<int>(std::lround(page.height * scale));
  checkRasterSize(page, dpi);
  const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_RGB24, d.width);
  if (stride <= 0) throw std::invalid_argument("cannot create an image surface that wide");
  d.pixels = FreshBuffer(static_cast<std::size_t>(stride) * static_cast<std::size_t>(d.height));
  d.surface.reset(cairo_image_surface_create_for_data(d.pixels.data(), CAIRO_FORMAT_RGB24, d.width,
                                                      d.height, stride));
  checkStatus(cairo_surface_status(d.surface.get()), "cannot create an image surface");
  drawOn(d.surface.get(), scale, draw);
  cairo_surface_flush(d.surface.get());
  return d;
}

// Row `y` of the surface as RGB: RGB24 keeps each pixel as a native-endian 0x00RRGGBB word.
void rgbRow(const Drawn& d, int y, std::uint8_t* to) {
  const unsigned char* data = cairo_image_surface_get_data(d.surface.get());
  const int stride = cairo_image_surface_get_stride(d.surface.get());
  const auto* from =
      reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
  for (int x = 0; x < d.width; ++x) {
    const std::uint32_t p = from[x];
    *to++ = static_cast<std::uint8_t>(p >> 16);
    *to++ = static_cast<std::uint8_t>(p >> 8);
    *to++ = static_cast<std::uint8_t>(p);
  }
}

}  // namespace

RasterImage rasterise(PageSize page, double dpi, const DrawFunction& draw) {
  const Drawn d = drawRaster(page, dpi, draw);
  RasterImage image;
  image.width = d.width;
  image.height = d.height;
  image.dpi = dpi;
  image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  for (int y = 0; y < image.height; ++y) {
    rgbRow(d, y, image.rgb.data() + static_cast<std::size_t>(y) * image.width * 3);
  }
  return image;
}

void writePng(std::ostream& out, const RasterImage& image) {
  writePngRgb(out, image.width, image.height, image.dpi, [&image](int y) { return image.row(y); });
}

namespace {

// Turns the drawn surface, in place, into the PNG's scanlines (png_writer.h): row y's 1 + 3w
// bytes start at y * (1 + 3w), never after its 4w bytes of pixels start, and each pixel is
// read before its own bytes or the row's filter byte overwrite it, so nothing unread is lost.
// This saves a second image-sized buffer (its pages) and a copy.
std::uint8_t* scanlinesInPlace(Drawn& d) {
  cairo_surface_flush(d.surface.get());
  std::uint8_t* data = cairo_image_surface_get_data(d.surface.get());
  const std::size_t stride =
      static_cast<std::size_t>(cairo_image_surface_get_stride(d.surface.get()));
  const std::size_t line = 1 + 3 * static_cast<std::size_t>(d.width);
  for (std::size_t y = 0; y < static_cast<std::size_t>(d.height); ++y) {
    const std::uint8_t* from = data + y * stride;
    std::uint8_t* to = data + y * line;
    for (int x = 0; x < d.width; ++x) {
      std::uint32_t p;
      std::memcpy(&p, from + 4 * static_cast<std::size_t>(x), sizeof p);
      to[1 + 3 * x] = static_cast<std::uint8_t>(p >> 16);
      to[2 + 3 * x] = static_cast<std::uint8_t>(p >> 8);
      to[3 + 3 * x] = static_cast<std::uint8_t>(p);
    }
    to[0] = 0;  // after the row's first pixel was read: for row 0 they share a byte
  }
  return data;
}

}  // namespace

void writePngFile(const std::string& path, PageSize page, double dpi, const DrawFunction& draw) {
  // Straight from the surface into the PNG's scanlines: no RasterImage in between.
  Drawn d = drawRaster(page, dpi, draw);
  const std::uint8_t* scanlines = scanlinesInPlace(d);
  OutputFile file(path);
  writePngScanlines(file.stream(), d.width, d.height, dpi, scanlines);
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
