#pragma once

// What an image may cost before it is drawn: the pixels a figure's --size, --dpi or
// --supersample ask for, against the memory limit (FDIT_MAX_IMAGE_BYTES, common/limits.h),
// checked before any drawing so a mistake is one line and no machine runs out of memory.

#include <cstdint>
#include <string>

namespace fdit::viz {

// Throws std::invalid_argument when a `width` x `height` px image, `bytes_per_pixel` bytes a
// pixel in memory for all its buffers, passes the image limit or `max_side` px a side (what
// the backend draws at most): "the image would be 31250 x 31250 px, 6.4 GiB in memory, above
// the limit of 1 GiB for the pixels of one image in memory (FDIT_MAX_IMAGE_BYTES=<bytes>
// raises it)". Callers add which options asked for it.
void checkImageBudget(double width, double height, std::uint64_t bytes_per_pixel, int max_side);

}  // namespace fdit::viz
