#include "fdit/viz/inspector/dot_layers.h"

#include <cstring>

#include "fdit/viz/gl/texture_parameters.h"

namespace fdit::viz {
namespace {

// FNV-1a over 64-bit words: a layer is known by its content, so whatever changed in the
// figure (moment, slab, zoom, window size) a changed layer is drawn again. A collision of two
// 64-bit hashes in a kept set of eight is not a practical concern.
class Hash {
 public:
  void add(double v) {
    std::uint64_t w = 0;
    std::memcpy(&w, &v, sizeof w);
    add(w);
  }
  void add(std::uint64_t w) {
    h_ ^= w;
    h_ *= 0x100000001b3ull;
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

std::uint64_t keyOf(const std::vector<Dot>& dots, double radius, const DotPlacement& placement,
                    const PixelArea& area) {
  Hash h;
  h.add(radius);
  h.add(placement.offset.x);
  h.add(placement.offset.y);
  h.add(placement.scale);
  for (int v : {area.x0, area.y0, area.width, area.height}) {
    h.add(static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)));
  }
  h.add(static_cast<std::uint64_t>(dots.size()));
  for (const Dot& d : dots) {
    h.add(d.centre.x);
    h.add(d.centre.y);
    h.add(d.fill.r);
    h.add(d.fill.g);
    h.add(d.fill.b);
    h.add(d.fill.a);
  }
  return h.value();
}

}  // namespace

DotLayers::~DotLayers() {
  for (const Layer& l : layers_) {
    const GLuint name = l.texture;
    glDeleteTextures(1, &name);
  }
}

std::uint32_t DotLayers::texture(const std::vector<Dot>& dots, double radius,
                                 const DotPlacement& placement, const PixelArea& area) {
  const std::uint64_t key = keyOf(dots, radius, placement, area);
  for (auto it = layers_.begin(); it != layers_.end(); ++it) {
    if (it->key != key) continue;
    layers_.splice(layers_.begin(), layers_, it);
    return layers_.front().texture;
  }
  const RgbaPicture picture = rasteriseDots(dots, radius, placement, area);
  ++rasterised_;
  GLuint name = 0;
  if (layers_.size() >= kKept) {  // reuse the least recently used layer's texture
    name = layers_.back().texture;
    layers_.pop_back();
  } else {
    glGenTextures(1, &name);
  }
  glBindTexture(GL_TEXTURE_2D, name);
  setSmoothClampedTexture();
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, picture.width, picture.height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, picture.rgba.data());
  layers_.push_front({key, name});
  return name;
}

}  // namespace fdit::viz
