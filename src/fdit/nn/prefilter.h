#pragma once

// Internal to PointIndex: the float pass of PrefilterKernel (block_kernels.h) over one block
// of kBlockLanes lanes, compiled for the widest vectors this CPU has (AVX-512, AVX2, or the
// SSE2 every x86-64 has; plain C++ elsewhere) and picked once at run time. It only decides
// which lanes get an exact distance, so the choice changes speed, never a result.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fdit::nn {

// What the pass needs of a query: its coordinates and weights as floats and the axes in the
// order to sum them (heaviest weight first).
struct PrefilterAxes {
  const float* q = nullptr;
  const float* w = nullptr;
  const std::uint8_t* order = nullptr;
  std::size_t n = 0;
  bool weighted = false;  // false: every weight is 1 (the Euclidean metric)
};

// Bit j set: lane j's float sum over every axis is <= threshold (a NaN lane never is). The
// pass may stop early, returning 0, once every lane's partial sum is past the threshold.
using PrefilterPass = std::uint32_t (*)(const float* block, const PrefilterAxes& axes,
                                        float threshold);

// The pass for this CPU (the widest of prefilterPasses()).
PrefilterPass prefilterPass();
// Its name: "avx512", "avx2", "sse2" or "portable" (benchmarks print it).
const char* prefilterPassName();

struct NamedPrefilterPass {
  const char* name;
  PrefilterPass pass;
};
// Every pass this CPU can run, the plain C++ one first and the widest last (tests compare them).
const std::vector<NamedPrefilterPass>& prefilterPasses();

}  // namespace fdit::nn
