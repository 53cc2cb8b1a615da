#include "fdit/viz/common/png_writer.h"

#include <libdeflate.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fdit/common/fresh_buffer.h"

namespace fdit::viz {
namespace {

// libdeflate at level 2, no PNG filter: on the busy 1200x1200 frame fdit_bench_render timed
// then (3000 uniform samples and a 2185-edge tree, built by hand before the planner wrote
// traces) it took ~12.5 ms and 647 kB, against ~17 ms and 651 kB for zlib at level 1 through
// libpng (which held half the PNG frame's time). A figure is mostly flat white, where filters
// only add work.
constexpr int kCompressionLevel = 2;

using Compressor = std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)>;

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// A chunk: length, type, data, CRC-32 of type and data (all big-endian).
void chunk(std::ostream& out, const char type[4], const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> head;
  putU32(head, static_cast<std::uint32_t>(size));
  head.insert(head.end(), type, type + 4);
  std::uint32_t crc = libdeflate_crc32(0, type, 4);
  if (size > 0) crc = libdeflate_crc32(crc, data, size);  // a null buffer would reset it
  std::vector<std::uint8_t> tail;
  putU32(tail, crc);
  out.write(reinterpret_cast<const char*>(head.data()), static_cast<std::streamsize>(head.size()));
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.write(reinterpret_cast<const char*>(tail.data()), static_cast<std::streamsize>(tail.size()));
}

}  // namespace

void writePngRgb(std::ostream& out, int width, int height, double dpi, const RgbRowSource& rows) {
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(width > 0 ? width : 0);
  writePngRows(out, width, height, dpi,
               [&](int y, std::uint8_t* to) { std::memcpy(to, rows(y), row_bytes); });
}

namespace {

void checkPngSize(int width, int height, double dpi) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("PNG size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  if (!(dpi > 0)) throw std::invalid_argument("PNG DPI must be positive");
}

}  // namespace

void writePngRows(std::ostream& out, int width, int height, double dpi, const RgbRowWriter& rows) {
  checkPngSize(width, height, dpi);
  // The scanlines, each led by its filter type (0: none); every byte is written below, so the
  // buffer is not zeroed first (fresh_buffer.h).
  const std::size_t stride = 1 + 3 * static_cast<std::size_t>(width);
  FreshBuffer raw(stride * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    std::uint8_t* line = raw.data() + stride * static_cast<std::size_t>(y);
    line[0] = 0;
    rows(y, line + 1);
  }
  writePngScanlines(out, width, height, dpi, raw.data());
}

void writePngScanlines(std::ostream& out, int width, int height, double dpi,
                       const std::uint8_t* scanlines) {
  checkPngSize(width, height, dpi);
  const std::size_t raw_size =
      (1 + 3 * static_cast<std::size_t>(width)) * static_cast<std::size_t>(height);
  Compressor compressor(libdeflate_alloc_compressor(kCompressionLevel),
                        &libdeflate_free_compressor);
  if (!compressor) throw std::runtime_error("PNG encoding failed: out of memory");
  // Not zeroed: only the compressed bytes (a tenth of the bound, for a figure) are touched.
  const std::size_t bound = libdeflate_zlib_compress_bound(compressor.get(), raw_size);
  const std::unique_ptr<std::uint8_t[]> data(new std::uint8_t[bound]);
  const std::size_t size =
      libdeflate_zlib_compress(compressor.get(), scanlines, raw_size, data.get(), bound);
  if (size == 0) throw std::runtime_error("PNG encoding failed: the compressor gave up");

  static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  out.write(reinterpret_cast<const char*>(kSignature), sizeof kSignature);
  std::vector<std::uint8_t> header;
  putU32(header, static_cast<std::uint32_t>(width));
  putU32(header, static_cast<std::uint32_t>(height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, no filter set, no
                                                 // interlace
  chunk(out, "IHDR", header.data(), header.size());
  std::vector<std::uint8_t> phys;
  const auto per_metre = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
  putU32(phys, per_metre);
  putU32(phys, per_metre);
  phys.push_back(1);  // unit: metre
  chunk(out, "pHYs", phys.data(), phys.size());
  chunk(out, "IDAT", data.get(), size);
  chunk(out, "IEND", nullptr, 0);
  if (!out) throw std::runtime_error("PNG encoding failed: the output stream refused the bytes");
}

}  // namespace fdit::viz
