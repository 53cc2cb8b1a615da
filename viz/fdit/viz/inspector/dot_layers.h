#pragma once

// The inspector's dot layers as GL textures (dot_raster.h), kept while a frame like the last
// one asks for them again: a still view rasterises nothing, a jump rasterises each layer once.

#include <cstdint>
#include <list>

#include "fdit/viz/inspector/dot_raster.h"

namespace fdit::viz {

class DotLayers {
 public:
  // Makes nothing until the first layer; destroy it while that GL context is current.
  DotLayers() = default;
  ~DotLayers();
  DotLayers(const DotLayers&) = delete;
  DotLayers& operator=(const DotLayers&) = delete;

  // The GL texture (RGBA, `area`'s size) of the dots drawn over `area`: one kept from an
  // earlier call with the same dots, radius, placement and area, else rasterised and uploaded
  // now into the current context.
  std::uint32_t texture(const std::vector<Dot>& dots, double radius, const DotPlacement& placement,
                        const PixelArea& area);

  // How many layers have been rasterised: for tests and benchmarks that must know which
  // frames did.
  std::uint64_t rasterised() const { return rasterised_; }

  // Layers kept at most: a figure has two (faded and on the slab), a few more cover a row.
  static constexpr std::size_t kKept = 8;

 private:
  struct Layer {
    std::uint64_t key = 0;
    std::uint32_t texture = 0;
  };
  std::list<Layer> layers_;  // most recently used first
  std::uint64_t rasterised_ = 0;
};

}  // namespace fdit::viz
