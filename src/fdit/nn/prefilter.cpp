#include "fdit/nn/prefilter.h"

#include <vector>

#include "fdit/nn/block_layout.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define FDIT_X86 1
#endif

namespace fdit::nn {
namespace {

static_assert(kBlockLanes == 32, "the vector passes below hold one block of 32 lanes");

// After how many axes the pass first asks whether every lane is past the threshold, and then
// every how many: a test costs a compare per vector and a branch the CPU mispredicts once a
// block, so not after every axis.
constexpr std::size_t kFirstTest = 4;
constexpr std::size_t kTestEvery = 2;

constexpr bool testAfter(std::size_t axes_done) {
  return axes_done >= kFirstTest && (axes_done - kFirstTest) % kTestEvery == 0;
}

std::uint32_t portablePass(const float* block, const PrefilterAxes& a, float threshold) {
  float acc[kBlockLanes] = {};
  for (std::size_t k = 0; k < a.n; ++k) {
    const std::size_t i = a.order[k];
    const float* x = block + i * kBlockLanes;
    const float qi = a.q[i], wi = a.weighted ? a.w[i] : 1.0f;
    for (std::size_t j = 0; j < kBlockLanes; ++j) {
      const float d = (x[j] - qi) * wi;
      acc[j] += d * d;
    }
    if (testAfter(k + 1) && k + 1 < a.n) {
      bool any = false;
      for (std::size_t j = 0; j < kBlockLanes; ++j) any = any || acc[j] <= threshold;
      if (!any) return 0;
    }
  }
  std::uint32_t mask = 0;
  for (std::size_t j = 0; j < kBlockLanes; ++j) {
    if (acc[j] <= threshold) mask |= 1u << j;
  }
  return mask;
}

#if FDIT_X86

std::uint32_t ssePass(const float* block, const PrefilterAxes& a, float threshold) {
  const __m128 t = _mm_set1_ps(threshold);
  __m128 acc[8];
  for (auto& v : acc) v = _mm_setzero_ps();
  for (std::size_t k = 0; k < a.n; ++k) {
    const std::size_t i = a.order[k];
    const float* x = block + i * kBlockLanes;
    const __m128 qi = _mm_set1_ps(a.q[i]);
    const __m128 wi = _mm_set1_ps(a.weighted ? a.w[i] : 1.0f);
    for (int v = 0; v < 8; ++v) {
      __m128 d = _mm_sub_ps(_mm_loadu_ps(x + 4 * v), qi);
      if (a.weighted) d = _mm_mul_ps(d, wi);
      acc[v] = _mm_add_ps(acc[v], _mm_mul_ps(d, d));
    }
    if (testAfter(k + 1) && k + 1 < a.n) {
      int any = 0;
      for (int v = 0; v < 8; ++v) any |= _mm_movemask_ps(_mm_cmple_ps(acc[v], t));
      if (!any) return 0;
    }
  }
  std::uint32_t mask = 0;
  for (int v = 0; v < 8; ++v) {
    mask |= static_cast<std::uint32_t>(_mm_movemask_ps(_mm_cmple_ps(acc[v], t))) << (4 * v);
  }
  return mask;
}

__attribute__((target("avx2"))) std::uint32_t avx2Pass(const float* block, const PrefilterAxes& a,
                                                       float threshold) {
  const __m256 t = _mm256_set1_ps(threshold);
  __m256 acc[4];
  for (auto& v : acc) v = _mm256_setzero_ps();
  for (std::size_t k = 0; k < a.n; ++k) {
    const std::size_t i = a.order[k];
    const float* x = block + i * kBlockLanes;
    const __m256 qi = _mm256_set1_ps(a.q[i]);
    const __m256 wi = _mm256_set1_ps(a.weighted ? a.w[i] : 1.0f);
    for (int v = 0; v < 4; ++v) {
      __m256 d = _mm256_sub_ps(_mm256_loadu_ps(x + 8 * v), qi);
      if (a.weighted) d = _mm256_mul_ps(d, wi);
      acc[v] = _mm256_add_ps(acc[v], _mm256_mul_ps(d, d));
    }
    if (testAfter(k + 1) && k + 1 < a.n) {
      int any = 0;
      for (int v = 0; v < 4; ++v) any |= _mm256_movemask_ps(_mm256_cmp_ps(acc[v], t, _CMP_LE_OQ));
      if (!any) return 0;
    }
  }
  std::uint32_t mask = 0;
  for (int v = 0; v < 4; ++v) {
    mask |= static_cast<std::uint32_t>(_mm256_movemask_ps(_mm256_cmp_ps(acc[v], t, _CMP_LE_OQ)))
            << (8 * v);
  }
  return mask;
}

// Axes two at a time into two accumulators a half-block, so that two additions are in flight
// per vector: the pass is otherwise bound by the latency of one add chain.
template <bool kWeighted>
__attribute__((target("avx512f"))) inline void avx512Axis(const float* block,
                                                          const PrefilterAxes& a, std::size_t k,
                                                          __m512& lo, __m512& hi) {
  const std::size_t i = a.order[k];
  const float* x = block + i * kBlockLanes;
  const __m512 qi = _mm512_set1_ps(a.q[i]);
  __m512 d0 = _mm512_sub_ps(_mm512_loadu_ps(x), qi);
  __m512 d1 = _mm512_sub_ps(_mm512_loadu_ps(x + 16), qi);
  if constexpr (kWeighted) {
    const __m512 wi = _mm512_set1_ps(a.w[i]);
    d0 = _mm512_mul_ps(d0, wi);
    d1 = _mm512_mul_ps(d1, wi);
  }
  lo = _mm512_add_ps(lo, _mm512_mul_ps(d0, d0));
  hi = _mm512_add_ps(hi, _mm512_mul_ps(d1, d1));
}

template <bool kWeighted>
__attribute__((target("avx512f"))) std::uint32_t avx512PassOf(const float* block,
                                                              const PrefilterAxes& a,
                                                              float threshold) {
  const __m512 t = _mm512_set1_ps(threshold);
  __m512 lo0 = _mm512_setzero_ps(), hi0 = _mm512_setzero_ps();
  __m512 lo1 = _mm512_setzero_ps(), hi1 = _mm512_setzero_ps();
  std::size_t k = 0;
  for (; k + 2 <= a.n; k += 2) {
    avx512Axis<kWeighted>(block, a, k, lo0, hi0);
    avx512Axis<kWeighted>(block, a, k + 1, lo1, hi1);
    if (testAfter(k + 2) && k + 2 < a.n &&
        (_mm512_cmp_ps_mask(_mm512_add_ps(lo0, lo1), t, _CMP_LE_OQ) |
         _mm512_cmp_ps_mask(_mm512_add_ps(hi0, hi1), t, _CMP_LE_OQ)) == 0) {
      return 0;
    }
  }
  if (k < a.n) avx512Axis<kWeighted>(block, a, k, lo0, hi0);
  const __m512 lo = _mm512_add_ps(lo0, lo1), hi = _mm512_add_ps(hi0, hi1);
  return static_cast<std::uint32_t>(_mm512_cmp_ps_mask(lo, t, _CMP_LE_OQ)) |
         (static_cast<std::uint32_t>(_mm512_cmp_ps_mask(hi, t, _CMP_LE_OQ)) << 16);
}

__attribute__((target("avx512f"))) std::uint32_t avx512Pass(const float* block,
                                                            const PrefilterAxes& a,
                                                            float threshold) {
  return a.weighted ? avx512PassOf<true>(block, a, threshold)
                    : avx512PassOf<false>(block, a, threshold);
}

#endif

std::vector<NamedPrefilterPass> available() {
  std::vector<NamedPrefilterPass> passes{{"portable", portablePass}};
#if FDIT_X86
  __builtin_cpu_init();
  passes.push_back({"sse2", ssePass});
  if (__builtin_cpu_supports("avx2")) passes.push_back({"avx2", avx2Pass});
  if (__builtin_cpu_supports("avx512f")) passes.push_back({"avx512", avx512Pass});
#endif
  return passes;
}

const NamedPrefilterPass& chosen() {
  static const NamedPrefilterPass best = available().back();
  return best;
}

}  // namespace

const std::vector<NamedPrefilterPass>& prefilterPasses() {
  static const std::vector<NamedPrefilterPass> passes = available();
  return passes;
}

PrefilterPass prefilterPass() {
  return chosen().pass;
}

const char* prefilterPassName() {
  return chosen().name;
}

}  // namespace fdit::nn
