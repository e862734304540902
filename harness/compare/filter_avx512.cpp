// filter_pass's inner loop for AVX-512 (compiled with -mavx512f; filter.cpp calls it only where
// the CPU has it). Each input vector loaded serves every chain that uses its offset (several
// kernels over one row, or several output rows of a vertical pass). The tail runs masked, lane
// for lane the same chain.
#include <immintrin.h>

#include "harness/compare/filter.h"

namespace glgrade::compare {
namespace {

// Q accumulators of 16 floats per chain: one chain alone needs eight in flight to cover the
// FMA latency; two or more chains interleave and need four each.
template <int K, int Q = (K == 1 ? 8 : 4)>
void chain(const float* const* src, const float* w, const uint8_t* use, int offsets, int n,
           float* const* out) {
  int i = 0;
  for (; i + 16 * Q <= n; i += 16 * Q) {
    __m512 a[K][Q];
    for (int j = 0; j < K; ++j)
      for (int q = 0; q < Q; ++q) a[j][q] = _mm512_setzero_ps();
    for (int t = 0; t < offsets; ++t) {
      const float* s = src[t] + i;
      __m512 v[Q];
      for (int q = 0; q < Q; ++q) v[q] = _mm512_loadu_ps(s + 16 * q);
      for (int j = 0; j < K; ++j) {
        // A chain without a tap here stays as it is (masked out, not added 0).
        const __mmask16 on = use[t] >> j & 1 ? 0xFFFF : 0;
        const __m512 wt = _mm512_set1_ps(w[t * K + j]);
        for (int q = 0; q < Q; ++q) a[j][q] = _mm512_mask3_fmadd_ps(v[q], wt, a[j][q], on);
      }
    }
    for (int j = 0; j < K; ++j)
      for (int q = 0; q < Q; ++q) _mm512_storeu_ps(out[j] + i + 16 * q, a[j][q]);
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
