// filter_pass's inner loop for AVX-512 (compiled with -mavx512f; filter.cpp calls it only where
// the CPU has it). Four accumulators of 16 floats keep the FMA unit busy through its latency;
// the tail runs masked, lane for lane the same chain.
#include <immintrin.h>

#include "harness/compare/filter.h"

namespace glgrade::compare {

void filter_chain_avx512(const float* const* src, const float* w, int taps, int n, float* out) {
  const __m512 zero = _mm512_setzero_ps();
  int i = 0;
  for (; i + 64 <= n; i += 64) {
    const __m512 w0 = _mm512_set1_ps(w[0]);
    const float* s = src[0] + i;
    __m512 a0 = _mm512_fmadd_ps(_mm512_loadu_ps(s), w0, zero);
    __m512 a1 = _mm512_fmadd_ps(_mm512_loadu_ps(s + 16), w0, zero);
    __m512 a2 = _mm512_fmadd_ps(_mm512_loadu_ps(s + 32), w0, zero);
    __m512 a3 = _mm512_fmadd_ps(_mm512_loadu_ps(s + 48), w0, zero);
    for (int t = 1; t < taps; ++t) {
      const __m512 wt = _mm512_set1_ps(w[t]);
      s = src[t] + i;
      a0 = _mm512_fmadd_ps(_mm512_loadu_ps(s), wt, a0);
      a1 = _mm512_fmadd_ps(_mm512_loadu_ps(s + 16), wt, a1);
      a2 = _mm512_fmadd_ps(_mm512_loadu_ps(s + 32), wt, a2);
      a3 = _mm512_fmadd_ps(_mm512_loadu_ps(s + 48), wt, a3);
    }
    _mm512_storeu_ps(out + i, a0);
    _mm512_storeu_ps(out + i + 16, a1);
    _mm512_storeu_ps(out + i + 32, a2);
    _mm512_storeu_ps(out + i + 48, a3);
  }
  for (; i < n; i += 16) {
    const __mmask16 m = n - i >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << (n - i)) - 1);
    __m512 a = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(m, src[0] + i), _mm512_set1_ps(w[0]), zero);
    for (int t = 1; t < taps; ++t)
      a = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(m, src[t] + i), _mm512_set1_ps(w[t]), a);
    _mm512_mask_storeu_ps(out + i, m, a);
  }
}

}  // namespace glgrade::compare
