#pragma once

#include <cstdint>
#include <functional>
#include <ostream>

namespace fdit::viz {

// Supplies row `y` (0 = top) of an image as `width` RGB triples, 8 bits each. The pointer need
// only stay valid until the next call.
using RgbRowSource = std::function<const std::uint8_t*(int y)>;

// Encodes an 8-bit RGB image as PNG and records `dpi` in its pHYs chunk, so a document that
// honours it places the figure at its intended size. The image data is compressed in one call
// to libdeflate (zlib format), the chunks around it are written here. Throws
// std::runtime_error if compression fails or the stream goes bad.
void writePngRgb(std::ostream& out, int width, int height, double dpi, const RgbRowSource& rows);

// Writes row `y` (0 = top) of an image as `width` RGB triples into `to`.
using RgbRowWriter = std::function<void(int y, std::uint8_t* to)>;

// The same, with each row written straight into the buffer that is compressed: a caller whose
// pixels are not RGB already (Cairo's 32-bit words) converts them there, so a large figure
// pays for no RGB copy of itself (a few MB to allocate, fault in and fill) before its PNG.
void writePngRows(std::ostream& out, int width, int height, double dpi, const RgbRowWriter& rows);

// The same from the PNG's scanlines as they are compressed: `height` rows of 1 + 3 * `width`
// bytes, each a 0 (no filter) then its RGB triples.
void writePngScanlines(std::ostream& out, int width, int height, double dpi,
                       const std::uint8_t* scanlines);

}  // namespace fdit::viz
