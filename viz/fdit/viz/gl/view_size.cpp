#include "fdit/viz/gl/view_size.h"

#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "fdit/viz/common/image_budget.h"

namespace fdit::viz {

ViewSize parseViewSize(const std::string& text) {
  ViewSize size;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> size.width >> x >> size.height) || x != 'x' || !in.eof() || size.width < 16 ||
      size.height < 16 || size.width > 8192 || size.height > 8192) {
    throw std::invalid_argument("expected WIDTHxHEIGHT, each 16..8192");
  }
  return size;
}

void checkViewBudget(const ViewSize& size) {
  // llvmpipe's largest framebuffer; in memory, the colour and depth buffers of the
  // supersampled view (4 bytes a pixel each) and the image read back from them.
  constexpr int kMaxSide = 16384;
  constexpr std::uint64_t kBytesPerPixel = 4 + 4 + 4;
  const double s = size.supersample;
  checkImageBudget(size.width * s, size.height * s, kBytesPerPixel, kMaxSide);
}

}  // namespace fdit::viz
