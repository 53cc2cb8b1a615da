#include "fdit/viz/common/rgb_image.h"

#include "fdit/common/output_file.h"
#include "fdit/viz/common/png_writer.h"

namespace fdit::viz {

Rgba RgbImage::at(int x, int y) const {
  const std::uint8_t* p = row(y) + 3 * x;
  return {p[0] / 255.0, p[1] / 255.0, p[2] / 255.0};
}

void writePng(const RgbImage& image, const std::string& path) {
  OutputFile out(path);
  // 96 dpi: the screen convention; the view has no physical size of its own.
  writePngRgb(out.stream(), image.width, image.height, 96.0, [&](int y) { return image.row(y); });
  out.commit();
}

}  // namespace fdit::viz
