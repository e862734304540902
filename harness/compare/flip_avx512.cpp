// flip_row_body built for AVX-512; flip.cpp calls it only when the CPU has it. Twice the AVX2
// build's lanes, and on this project's Zen 4 machine half its time per pixel (bench/compare).
// Built with -ffp-contract=off: AVX-512 has FMA, and a contracted multiply-add would round
// differently from the AVX2 and baseline builds, which have none.
#include "harness/compare/flip_pixel.h"

namespace glgrade::compare {

void flip_row_avx512(const float* ry, const float* rx, const float* rz, const float* sy,
                     const float* sx, const float* sz, const float* rex, const float* rey,
                     const float* rpx, const float* rpy, const float* sex, const float* sey,
                     const float* spx, const float* spy, int n, float cmax, float* err) {
  flip_row_body(ry, rx, rz, sy, sx, sz, rex, rey, rpx, rpy, sex, sey, spx, spy, n, cmax, err);
}

}  // namespace glgrade::compare
