// filter_pass's inner loop for AVX-512 (compiled with -mavx512f; filter.cpp calls it only where
// the CPU has it). Four accumulators of 16 floats per kernel keep the FMA unit busy through its
// latency, and each input vector loaded serves every kernel that uses its offset: the
// horizontal passes are bound by loads that straddle cache lines. The tail runs masked, lane
// for lane the same chain.
#include <immintrin.h>

#include "harness/compare/filter.h"

namespace glgrade::compare {
namespace {

template <int K>
void chain(const float* const* src, const float* w, const uint8_t* use, int offsets, int n,
           float* const* out) {
  int i = 0;
  for (; i + 64 <= n; i += 64) {
    __m512 a[K][4];
    for (int j = 0; j < K; ++j)
      for (int q = 0; q < 4; ++q) a[j][q] = _mm512_setzero_ps();
    for (int t = 0; t < offsets; ++t) {
      const float* s = src[t] + i;
      const __m512 v0 = _mm512_loadu_ps(s), v1 = _mm512_loadu_ps(s + 16),
                   v2 = _mm512_loadu_ps(s + 32), v3 = _mm512_loadu_ps(s + 48);
      for (int j = 0; j < K; ++j) {
        // A kernel without a tap here keeps its chain as it is (masked out, not added 0).
        const __mmask16 on = use[t] >> j & 1 ? 0xFFFF : 0;
        const __m512 wt = _mm512_set1_ps(w[t * K + j]);
        a[j][0] = _mm512_mask3_fmadd_ps(v0, wt, a[j][0], on);
        a[j][1] = _mm512_mask3_fmadd_ps(v1, wt, a[j][1], on);
        a[j][2] = _mm512_mask3_fmadd_ps(v2, wt, a[j][2], on);
        a[j][3] = _mm512_mask3_fmadd_ps(v3, wt, a[j][3], on);
      }
    }
    for (int j = 0; j < K; ++j)
      for (int q = 0; q < 4; ++q) _mm512_storeu_ps(out[j] + i + 16 * q, a[j][q]);
  }
  for (; i < n; i += 16) {
    const __mmask16 m = n - i >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << (n - i)) - 1);
    __m512 a[K];
    for (int j = 0; j < K; ++j) a[j] = _mm512_setzero_ps();
    for (int t = 0; t < offsets; ++t) {
      const __m512 v = _mm512_maskz_loadu_ps(m, src[t] + i);
      for (int j = 0; j < K; ++j) {
        const __mmask16 on = use[t] >> j & 1 ? 0xFFFF : 0;
        a[j] = _mm512_mask3_fmadd_ps(v, _mm512_set1_ps(w[t * K + j]), a[j], on);
      }
    }
    for (int j = 0; j < K; ++j) _mm512_mask_storeu_ps(out[j] + i, m, a[j]);
  }
}

}  // namespace

void filter_chain_avx512(const float* const* src, const float* w, const uint8_t* use, int offsets,
                         int count, int n, float* const* out) {
  switch (count) {
    case 1:
      return chain<1>(src, w, use, offsets, n, out);
    case 2:
      return chain<2>(src, w, use, offsets, n, out);
    case 3:
      return chain<3>(src, w, use, offsets, n, out);
    default:
      return chain<4>(src, w, use, offsets, n, out);
  }
}

}  // namespace glgrade::compare
