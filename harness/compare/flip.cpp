#include "harness/compare/flip.h"

#include <array>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "harness/compare/tiles.h"

namespace glgrade::compare {
namespace {

constexpr float kPi = 3.14159265358979f;
// Reference white used by FLIP (D65, Y = 1).
constexpr float kWx = 0.950428545f, kWy = 1.0f, kWz = 1.088900371f;
constexpr float kQc = 0.7f, kPc = 0.4f, kPt = 0.95f;  // colour pipeline (paper, Sec. 4.1)
constexpr float kFeatureWidth = 0.082f;               // degrees (Sec. 4.2)

// Sum of Gaussians CSF per opponent channel (Y, Cx, Cz), from the paper's Table 1.
struct Csf {
  float a1, b1, a2, b2;
};
constexpr std::array<Csf, 3> kCsf{
    {{1.0f, 0.0047f, 0.0f, 1e-5f}, {1.0f, 0.0053f, 0.0f, 1e-5f}, {34.1f, 0.04f, 13.5f, 0.025f}}};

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
  const float cube = fast_cbrt(t), linear = t / (3 * d * d) + 4.0f / 29.0f;
  return t > d * d * d ? cube : linear;
}

// Linear RGB -> Hunt-adjusted CIELab (L, 0.01 L a, 0.01 L b).
inline void linear_to_hunt(float r, float g, float b, float& L, float& A, float& B) {
  float x, y, z;
  linear_to_xyz(r, g, b, x, y, z);
  const float fx = lab_f(x / kWx), fy = lab_f(y / kWy), fz = lab_f(z / kWz);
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

struct Kernels {
  // Colour: channel c is the sum over its terms of weight * separable(g, g).
  struct Term {
    cv::Mat g;
    float weight;
  };
  std::array<std::vector<Term>, 3> colour;
  cv::Mat gauss, edge, point;  // feature detection, 1-D
  int margin = 0;
  float cmax = 1.0f;
};

cv::Mat gaussian_1d(int radius, float variance_px) {
  cv::Mat g(2 * radius + 1, 1, CV_32F);
  for (int i = -radius; i <= radius; ++i)
    g.at<float>(i + radius) = std::exp(-0.5f * i * i / variance_px);
  return g;
}

// Scales positive and negative weights separately to sum to +1 and -1 (paper, Sec. 4.2).
void normalize_signed(cv::Mat& k) {
  float pos = 0, neg = 0;
  for (int i = 0; i < k.rows; ++i) (k.at<float>(i) > 0 ? pos : neg) += k.at<float>(i);
  for (int i = 0; i < k.rows; ++i) k.at<float>(i) /= k.at<float>(i) > 0 ? pos : -neg;
}

Kernels make_kernels(double ppd) {
  Kernels k;
  for (int c = 0; c < 3; ++c) {
    const Csf& s = kCsf[c];
    // exp(-pi^2 d^2 / b) is a Gaussian of variance b / (2 pi^2) degrees^2.
    const float widest = s.a2 > 0 ? std::max(s.b1, s.b2) : s.b1;
    const int radius = int(std::ceil(3.0f * std::sqrt(widest / (2 * kPi * kPi)) * float(ppd)));
    k.margin = std::max(k.margin, radius);
    float total = 0;
    std::vector<std::pair<cv::Mat, float>> raw;
    for (auto [a, b] : {std::pair{s.a1, s.b1}, std::pair{s.a2, s.b2}}) {
      if (a == 0) continue;
      const float var_px = b / (2 * kPi * kPi) * float(ppd * ppd);
      cv::Mat g = gaussian_1d(radius, var_px);
      const float sum = float(cv::sum(g)[0]);
      const float amplitude = a * std::sqrt(kPi / b);
      raw.emplace_back(g / sum, amplitude * sum * sum);  // 2-D mass of this term
      total += amplitude * sum * sum;
    }
    for (auto& [g, mass] : raw) k.colour[c].push_back({g, mass / total});
  }
  const float sd = 0.5f * kFeatureWidth * float(ppd);
  const int fr = int(std::ceil(3.0f * sd));
  k.margin = std::max(k.margin, fr);
  k.gauss = gaussian_1d(fr, sd * sd);
  k.gauss /= cv::sum(k.gauss)[0];
  k.edge = k.gauss.clone();
  k.point = k.gauss.clone();
  for (int i = -fr; i <= fr; ++i) {
    k.edge.at<float>(i + fr) *= -float(i);
    k.point.at<float>(i + fr) *= float(i * i) / (sd * sd) - 1.0f;
  }
  normalize_signed(k.edge);
  normalize_signed(k.point);
  float gl, ga, gb, bl, ba, bb;
  linear_to_hunt(0, 1, 0, gl, ga, gb);
  linear_to_hunt(0, 0, 1, bl, ba, bb);
  k.cmax = std::pow(hyab(gl, ga, gb, bl, ba, bb), kQc);
  return k;
}

struct Planes {
  cv::Mat y, cx, cz;  // YCxCz, CV_32F
};

Planes to_ycxcz(const cv::Mat& rgba, const std::array<float, 256>& lut) {
  Planes p{cv::Mat(rgba.size(), CV_32F), cv::Mat(rgba.size(), CV_32F),
           cv::Mat(rgba.size(), CV_32F)};
  for (int r = 0; r < rgba.rows; ++r) {
    const uint8_t* s = rgba.ptr<uint8_t>(r);
    float *py = p.y.ptr<float>(r), *px = p.cx.ptr<float>(r), *pz = p.cz.ptr<float>(r);
    for (int i = 0; i < rgba.cols; ++i) {
      float x, y, z;
      linear_to_xyz(lut[s[4 * i]], lut[s[4 * i + 1]], lut[s[4 * i + 2]], x, y, z);
      py[i] = 116.0f * (y / kWy) - 16.0f;
      px[i] = 500.0f * (x / kWx - y / kWy);
      pz[i] = 200.0f * (y / kWy - z / kWz);
    }
  }
  return p;
}

cv::Mat sep(const cv::Mat& src, const cv::Mat& kx, const cv::Mat& ky) {
  cv::Mat dst;
  cv::sepFilter2D(src, dst, CV_32F, kx, ky, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  return dst;
}

cv::Mat csf_filter(const cv::Mat& plane, const std::vector<Kernels::Term>& terms) {
  cv::Mat out = sep(plane, terms[0].g, terms[0].g) * terms[0].weight;
  for (size_t t = 1; t < terms.size(); ++t)
    out += sep(plane, terms[t].g, terms[t].g) * terms[t].weight;
  return out;
}

struct Features {
  cv::Mat edge, point;  // magnitudes
};

Features features(const cv::Mat& ycxcz_y, const Kernels& k) {
  const cv::Mat lum = (ycxcz_y + 16.0f) / 116.0f;  // normalised achromatic channel, [0, 1]
  Features f;
  cv::magnitude(sep(lum, k.edge, k.gauss), sep(lum, k.gauss, k.edge), f.edge);
  cv::magnitude(sep(lum, k.point, k.gauss), sep(lum, k.gauss, k.point), f.point);
  return f;
}

// Filtered YCxCz -> clamped linear RGB -> Hunt Lab, for one pixel.
inline void filtered_to_hunt(float Y, float Cx, float Cz, float& L, float& A, float& B) {
  const float yy = (Y + 16.0f) / 116.0f;
  const float x = kWx * (Cx / 500.0f + yy), y = kWy * yy, z = kWz * (yy - Cz / 200.0f);
  auto clamp01 = [](float v) { return std::min(1.0f, std::max(0.0f, v)); };
  const float r = clamp01(3.2404542f * x - 1.5371385f * y - 0.4985314f * z);
  const float g = clamp01(-0.9692660f * x + 1.8760108f * y + 0.0415560f * z);
  const float b = clamp01(0.0556434f * x - 0.2040259f * y + 1.0572252f * z);
  linear_to_hunt(r, g, b, L, A, B);
}

}  // namespace

FlipResult flip_ldr(const cv::Mat& ref, const cv::Mat& sub, double ppd, const cv::Mat& changed,
                    bool want_map) {
  CV_Assert(ref.type() == CV_8UC4 && sub.type() == CV_8UC4 && ref.size() == sub.size());
  FlipResult res;
  if (want_map) res.map = cv::Mat::zeros(ref.size(), CV_32F);
  if (ref.empty()) return res;
  std::array<float, 256> lut;
  for (int i = 0; i < 256; ++i) lut[i] = srgb_to_linear(i / 255.0f);
  const Kernels k = make_kernels(ppd);
  const float knee = kPc * k.cmax;
  // Pixels farther than the widest kernel radius from any change have error exactly 0; inside
  // a dirty tile most pixels are such, so the per-pixel colour maths is skipped for them.
  cv::Mat near;
  if (!changed.empty()) {
    const int d = 2 * k.margin + 1;
    cv::dilate(changed, near, cv::getStructuringElement(cv::MORPH_RECT, {d, d}));
  }
  // Weighted percentiles from a fine histogram: sorting every error would cost more than FLIP.
  constexpr int kBins = 4096;
  std::vector<double> weight(kBins, 0.0);
  double total = 0;
  float peak = 0;
  // Spans of 256 px keep each float plane near 90 KiB at ppd 67.
  for_each_dirty_span(ref.size(), changed, k.margin, 256, [&](cv::Rect inner, cv::Rect outer) {
    const Planes pr = to_ycxcz(ref(outer), lut), ps = to_ycxcz(sub(outer), lut);
    const cv::Mat ry = csf_filter(pr.y, k.colour[0]), rx = csf_filter(pr.cx, k.colour[1]),
                  rz = csf_filter(pr.cz, k.colour[2]);
    const cv::Mat sy = csf_filter(ps.y, k.colour[0]), sx = csf_filter(ps.cx, k.colour[1]),
                  sz = csf_filter(ps.cz, k.colour[2]);
    const Features fr = features(pr.y, k), fs = features(ps.y, k);
    const int ox = inner.x - outer.x, oy = inner.y - outer.y;
    std::vector<float> err_row(inner.width);
    float* err = err_row.data();
    // Locals, not captures, so the vectoriser sees loop invariants.
    const float cmax = k.cmax, kn = knee, low_gain = kPt / knee,
                high_gain = (1 - kPt) / (cmax - kn);
    for (int r = 0; r < inner.height; ++r) {
      const int o = oy + r;
      const float *p_ry = ry.ptr<float>(o) + ox, *p_rx = rx.ptr<float>(o) + ox,
                  *p_rz = rz.ptr<float>(o) + ox, *p_sy = sy.ptr<float>(o) + ox,
                  *p_sx = sx.ptr<float>(o) + ox, *p_sz = sz.ptr<float>(o) + ox;
      const float *p_re = fr.edge.ptr<float>(o) + ox, *p_se = fs.edge.ptr<float>(o) + ox,
                  *p_rp = fr.point.ptr<float>(o) + ox, *p_sp = fs.point.ptr<float>(o) + ox;
      // Branch-free over the whole row so it vectorises; far pixels are zeroed afterwards.
      for (int i = 0; i < inner.width; ++i) {
        float l1, a1, b1, l2, a2, b2;
        filtered_to_hunt(p_ry[i], p_rx[i], p_rz[i], l1, a1, b1);
        filtered_to_hunt(p_sy[i], p_sx[i], p_sz[i], l2, a2, b2);
        const float e = fast_pow(hyab(l1, a1, b1, l2, a2, b2), kQc);
        const float low = e * low_gain, high = kPt + (e - kn) * high_gain;
        const float colour = std::min(e < kn ? low : high, 1.0f);
        const float de = std::abs(p_re[i] - p_se[i]), dp = std::abs(p_rp[i] - p_sp[i]);
        const float feature = std::min(std::sqrt(std::max(de, dp) * float(M_SQRT1_2)), 1.0f);
        err[i] = fast_pow(colour, 1.0f - feature);
      }
      const uint8_t* keep = near.empty() ? nullptr : near.ptr<uint8_t>(inner.y + r) + inner.x;
      float* out = want_map ? res.map.ptr<float>(inner.y + r) + inner.x : nullptr;
      for (int i = 0; i < inner.width; ++i) {
        const float v = (keep && !keep[i]) ? 0.0f : err[i];
        if (out) out[i] = v;
        if (v <= 0.0f) continue;
        weight[std::min(kBins - 1, int(v * kBins))] += v;
        total += v;
        peak = std::max(peak, v);
      }
    }
  });
  res.mean = total / double(ref.total());
  res.max = peak;
  if (total > 0) {
    auto percentile = [&](double q) {
      double acc = 0;
      for (int b = 0; b < kBins; ++b) {
        if (acc + weight[b] >= q * total && weight[b] > 0) {
          return (b + (q * total - acc) / weight[b]) / kBins;
        }
        acc += weight[b];
      }
      return double(peak);
    };
    res.weighted_q1 = std::min<double>(percentile(0.25), peak);
    res.weighted_median = std::min<double>(percentile(0.5), peak);
    res.weighted_q3 = std::min<double>(percentile(0.75), peak);
  }
  return res;
}

}  // namespace glgrade::compare
