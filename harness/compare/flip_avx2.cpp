// flip_row_body and ycxcz_row_body built for AVX2; flip.cpp calls it only when the CPU has it.
#include "harness/compare/flip_pixel.h"

namespace glgrade::compare {

void flip_row_avx2(const float* ry, const float* rx, const float* rz, const float* sy,
                   const float* sx, const float* sz, const float* rex, const float* rey,
                   const float* rpx, const float* rpy, const float* sex, const float* sey,
                   const float* spx, const float* spy, int n, float cmax, float* err) {
  flip_row_body(ry, rx, rz, sy, sx, sz, rex, rey, rpx, rpy, sex, sey, spx, spy, n, cmax, err);
}

void ycxcz_row_avx2(const uint8_t* rgba, int n, const float* lut, float* y, float* cx, float* cz) {
  ycxcz_row_body(rgba, n, lut, y, cx, cz);
}

}  // namespace glgrade::compare
