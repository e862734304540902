// LDR-FLIP's per-pixel maths, shared by flip.cpp and flip_avx2.cpp, which compiles the same
// loop for AVX2 (the loop is most of FLIP's arithmetic: a dozen divisions and five square
// roots per pixel). Everything here has internal linkage on purpose: an inline function with
// external linkage built once with -mavx2 and once without would be merged by the linker, and
// the AVX2 copy could then run on a CPU without it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace glgrade::compare {
namespace {

// Reference white used by FLIP (D65, Y = 1).
constexpr float kWx = 0.950428545f, kWy = 1.0f, kWz = 1.088900371f;
constexpr float kQc = 0.7f, kPc = 0.4f, kPt = 0.95f;  // colour pipeline (paper, Sec. 4.1)

inline float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

inline void linear_to_xyz(float r, float g, float b, float& x, float& y, float& z) {
  x = 0.4124564f * r + 0.3575761f * g + 0.1804375f * b;
  y = 0.2126729f * r + 0.7151522f * g + 0.0721750f * b;
  z = 0.0193339f * r + 0.1191920f * g + 0.9503041f * b;
}

// Cube root for t in [0, 2]: exponent-thirding guess plus two Newton steps, ~1e-5 relative,
// far below what the 8-bit inputs resolve.
inline float fast_cbrt(float t) {
  t = std::max(t, 1e-30f);  // keeps every vector lane finite; lab_f discards small-t lanes
  uint32_t i;
  std::memcpy(&i, &t, 4);
  i = i / 3 + 709921077u;
  float y;
  std::memcpy(&y, &i, 4);
  for (int k = 0; k < 2; ++k) y = (2.0f * y + t / (y * y)) * (1.0f / 3.0f);
  return y;
}

inline float lab_f(float t) {
  constexpr float d = 6.0f / 29.0f;
  const float cube = fast_cbrt(t), linear = t * (1.0f / (3 * d * d)) + 4.0f / 29.0f;
  return t > d * d * d ? cube : linear;
}

// Linear RGB -> Hunt-adjusted CIELab (L, 0.01 L a, 0.01 L b).
inline void linear_to_hunt(float r, float g, float b, float& L, float& A, float& B) {
  float x, y, z;
  linear_to_xyz(r, g, b, x, y, z);
  const float fx = lab_f(x * (1.0f / kWx)), fy = lab_f(y * (1.0f / kWy)),
              fz = lab_f(z * (1.0f / kWz));
  L = 116.0f * fy - 16.0f;
  A = 0.01f * L * 500.0f * (fx - fy);
  B = 0.01f * L * 200.0f * (fy - fz);
}

// x^p for x >= 0 as exp2(p log2 x), branch-free so the per-pixel loops vectorise (libm's powf
// does not). log2 by the atanh series on a mantissa in [sqrt(1/2), sqrt(2)), exp2 by a
// degree-6 Taylor polynomial around 1/2: both ~1e-7 relative.
inline float fast_log2(float x) {
  uint32_t i;
  std::memcpy(&i, &x, 4);
  int e = int(i >> 23) - 127;
  i = (i & 0x007FFFFFu) | 0x3F800000u;  // mantissa in [1, 2)
  float m;
  std::memcpy(&m, &i, 4);
  const bool high = m > 1.41421356f;
  m = high ? m * 0.5f : m;
  e = high ? e + 1 : e;
  const float t = (m - 1.0f) / (m + 1.0f), t2 = t * t;
  const float series = t * (2.0f + t2 * (2.0f / 3 + t2 * (2.0f / 5 + t2 * (2.0f / 7))));
  return float(e) + series * 1.44269504f;
}

inline float fast_exp2(float y) {
  y = std::max(y, -126.0f);
  const float t = float(int(y));
  const float n = y < t ? t - 1.0f : t;  // floor without SSE4.1's roundps
  const float g = (y - n - 0.5f) * 0.69314718f;
  const float p =
      1.0f + g * (1.0f + g * (0.5f + g * (1.0f / 6 +
                                          g * (1.0f / 24 + g * (1.0f / 120 + g * (1.0f / 720))))));
  const uint32_t bits = uint32_t(int(n) + 127) << 23;
  float scale;
  std::memcpy(&scale, &bits, 4);
  return scale * p * 1.41421356f;
}

inline float fast_pow(float x, float p) {
  const float r = fast_exp2(p * fast_log2(std::max(x, 1e-30f)));
  return x > 0.0f ? r : 0.0f;
}

inline float hyab(float l1, float a1, float b1, float l2, float a2, float b2) {
  return std::abs(l1 - l2) + std::sqrt((a1 - a2) * (a1 - a2) + (b1 - b2) * (b1 - b2));
}
// Filtered YCxCz -> clamped linear RGB -> Hunt Lab, for one pixel. Constant divisors are
// written as reciprocal products throughout (GCC keeps a true division otherwise, and
// divisions are the bottleneck of the per-pixel loop); the results move by an ulp at most.
inline void filtered_to_hunt(float Y, float Cx, float Cz, float& L, float& A, float& B) {
  const float yy = (Y + 16.0f) * (1.0f / 116.0f);
  const float x = kWx * (Cx * (1.0f / 500.0f) + yy), y = kWy * yy,
              z = kWz * (yy - Cz * (1.0f / 200.0f));
  auto clamp01 = [](float v) { return std::min(1.0f, std::max(0.0f, v)); };
  const float r = clamp01(3.2404542f * x - 1.5371385f * y - 0.4985314f * z);
  const float g = clamp01(-0.9692660f * x + 1.8760108f * y + 0.0415560f * z);
  const float b = clamp01(0.0556434f * x - 0.2040259f * y + 1.0572252f * z);
  linear_to_hunt(r, g, b, L, A, B);
}

// sRGB8 RGBA -> YCxCz for n pixels; lut: sRGB byte -> linear. With AVX2 the lookups become
// gathers and the whole loop vectorises.
inline void ycxcz_row_body(const uint8_t* __restrict s, int n, const float* __restrict lut,
                           float* __restrict py, float* __restrict px, float* __restrict pz) {
  for (int i = 0; i < n; ++i) {
    float x, y, z;
    linear_to_xyz(lut[s[4 * i]], lut[s[4 * i + 1]], lut[s[4 * i + 2]], x, y, z);
    py[i] = 116.0f * (y * (1.0f / kWy)) - 16.0f;
    px[i] = 500.0f * (x * (1.0f / kWx) - y * (1.0f / kWy));
    pz[i] = 200.0f * (y * (1.0f / kWy) - z * (1.0f / kWz));
  }
}

// Error of n pixels from the filtered planes of both images. Branch-free and restrict-qualified
// so it vectorises; far pixels are zeroed by the caller.
inline void flip_row_body(const float* __restrict ry, const float* __restrict rx,
                          const float* __restrict rz, const float* __restrict sy,
                          const float* __restrict sx, const float* __restrict sz,
                          const float* __restrict rex, const float* __restrict rey,
                          const float* __restrict rpx, const float* __restrict rpy,
                          const float* __restrict sex, const float* __restrict sey,
                          const float* __restrict spx, const float* __restrict spy, int n,
                          float cmax, float* __restrict err) {
  const float kn = kPc * cmax, low_gain = kPt / kn, high_gain = (1 - kPt) / (cmax - kn);
  for (int i = 0; i < n; ++i) {
    float l1, a1, b1, l2, a2, b2;
    filtered_to_hunt(ry[i], rx[i], rz[i], l1, a1, b1);
    filtered_to_hunt(sy[i], sx[i], sz[i], l2, a2, b2);
    const float e = fast_pow(hyab(l1, a1, b1, l2, a2, b2), kQc);
    const float low = e * low_gain, high = kPt + (e - kn) * high_gain;
    const float colour = std::min(e < kn ? low : high, 1.0f);
    const float re = std::sqrt(rex[i] * rex[i] + rey[i] * rey[i]),
                se = std::sqrt(sex[i] * sex[i] + sey[i] * sey[i]);
    const float rp = std::sqrt(rpx[i] * rpx[i] + rpy[i] * rpy[i]),
                sp = std::sqrt(spx[i] * spx[i] + spy[i] * spy[i]);
    const float de = std::abs(re - se), dp = std::abs(rp - sp);
    const float feature = std::min(std::sqrt(std::max(de, dp) * float(M_SQRT1_2)), 1.0f);
    err[i] = fast_pow(colour, 1.0f - feature);
  }
}

}  // namespace

// The AVX2 builds of flip_row_body and ycxcz_row_body (flip_avx2.cpp); call them only when
// the CPU has AVX2.
void flip_row_avx2(const float* ry, const float* rx, const float* rz, const float* sy,
                   const float* sx, const float* sz, const float* rex, const float* rey,
                   const float* rpx, const float* rpy, const float* sex, const float* sey,
                   const float* spx, const float* spy, int n, float cmax, float* err);

// The AVX-512 build of flip_row_body (flip_avx512.cpp); only when the CPU has AVX-512F.
void flip_row_avx512(const float* ry, const float* rx, const float* rz, const float* sy,
                     const float* sx, const float* sz, const float* rex, const float* rey,
                     const float* rpx, const float* rpy, const float* sex, const float* sey,
                     const float* spx, const float* spy, int n, float cmax, float* err);

void ycxcz_row_avx2(const uint8_t* rgba, int n, const float* lut, float* y, float* cx, float* cz);

}  // namespace glgrade::compare
