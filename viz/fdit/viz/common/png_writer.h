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

}  // namespace fdit::viz
