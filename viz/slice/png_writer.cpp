#include "slice/png_writer.h"

#include <png.h>

#include <cmath>
#include <csetjmp>
#include <stdexcept>
#include <string>

namespace fdit::viz {
namespace {

// Speed over size, and for a figure (flat white, a few thousand small marks) no filter at
// zlib level 1 is also the smallest: on a 1200x1200 frame it took 23 ms and 667 kB, against
// 73 ms and 792 kB for level 6 with adaptive filters and 37 ms / 796 kB for level 3 with Sub.
constexpr int kCompressionLevel = 1;

// libpng reports errors by longjmp to the setjmp in encode(); the message travels in the
// error pointer. Nothing between the setjmp and libpng owns resources that need unwinding.
struct ErrorSink {
  std::string message;
};

void onError(png_structp png, png_const_charp message) {
  static_cast<ErrorSink*>(png_get_error_ptr(png))->message = message;
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

void onWrite(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::ostream*>(png_get_io_ptr(png));
  out->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(length));
  if (!*out) png_error(png, "the output stream refused the bytes");
}

void onFlush(png_structp png) {
  static_cast<std::ostream*>(png_get_io_ptr(png))->flush();
}

// Owns libpng's two structures for the length of one encode.
class PngWriteStruct {
 public:
  explicit PngWriteStruct(ErrorSink* errors) {
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, errors, onError, onWarning);
    if (png_ == nullptr) throw std::runtime_error("PNG encoding failed: out of memory");
    info_ = png_create_info_struct(png_);
    if (info_ == nullptr) {
      png_destroy_write_struct(&png_, nullptr);
      throw std::runtime_error("PNG encoding failed: out of memory");
    }
  }
  ~PngWriteStruct() { png_destroy_write_struct(&png_, &info_); }
  PngWriteStruct(const PngWriteStruct&) = delete;
  PngWriteStruct& operator=(const PngWriteStruct&) = delete;

  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

void writeImage(png_structp png, png_infop info, std::ostream& out, int width, int height,
                double dpi, const RgbRowSource& rows) {
  png_set_write_fn(png, &out, onWrite, onFlush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  const auto per_metre = static_cast<png_uint_32>(std::lround(dpi / 0.0254));
  png_set_pHYs(png, info, per_metre, per_metre, PNG_RESOLUTION_METER);
  png_set_compression_level(png, kCompressionLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, rows(y));
  png_write_end(png, nullptr);
}

// False when libpng gave up (the message is in the error sink).
bool encode(png_structp png, png_infop info, std::ostream& out, int width, int height, double dpi,
            const RgbRowSource& rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  writeImage(png, info, out, width, height, dpi, rows);
  return true;
}

}  // namespace

void writePngRgb(std::ostream& out, int width, int height, double dpi, const RgbRowSource& rows) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("PNG size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  if (!(dpi > 0)) throw std::invalid_argument("PNG DPI must be positive");
  ErrorSink errors;
  PngWriteStruct s(&errors);
  if (!encode(s.png(), s.info(), out, width, height, dpi, rows)) {
    throw std::runtime_error("PNG encoding failed: " + errors.message);
  }
}

}  // namespace fdit::viz
