#include "harness/compare/flip.h"

#include <array>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "harness/compare/filter.h"
#include "harness/compare/flip_pixel.h"
#include "harness/compare/tiles.h"

namespace glgrade::compare {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kFeatureWidth = 0.082f;  // degrees (Sec. 4.2)

// Sum of Gaussians CSF per opponent channel (Y, Cx, Cz), from the paper's Table 1.
struct Csf {
  float a1, b1, a2, b2;
};
constexpr std::array<Csf, 3> kCsf{
    {{1.0f, 0.0047f, 0.0f, 1e-5f}, {1.0f, 0.0053f, 0.0f, 1e-5f}, {34.1f, 0.04f, 13.5f, 0.025f}}};

using FlipRow = void (*)(const float*, const float*, const float*, const float*, const float*,
                         const float*, const float*, const float*, const float*, const float*,
                         const float*, const float*, const float*, const float*, int, float,
                         float*);

void ycxcz_row_baseline(const uint8_t* rgba, int n, const float* lut, float* y, float* cx,
                        float* cz) {
  ycxcz_row_body(rgba, n, lut, y, cx, cz);
}

void flip_row_baseline(const float* ry, const float* rx, const float* rz, const float* sy,
                       const float* sx, const float* sz, const float* rex, const float* rey,
                       const float* rpx, const float* rpy, const float* sex, const float* sey,
                       const float* spx, const float* spy, int n, float cmax, float* err) {
  flip_row_body(ry, rx, rz, sy, sx, sz, rex, rey, rpx, rpy, sex, sey, spx, spy, n, cmax, err);
}

// The AVX2 build where the CPU has it: twice the lanes, the same operations in the same order.
bool have_avx2() {
#ifdef GLGRADE_FLIP_AVX2
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

bool have_avx512() {
#ifdef GLGRADE_FLIP_AVX2
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f");
#else
  return false;
#endif
}

FlipRow pick_flip_row() {
  return have_avx512() ? flip_row_avx512 : have_avx2() ? flip_row_avx2 : flip_row_baseline;
}

using YcxczRow = void (*)(const uint8_t*, int, const float*, float*, float*, float*);
YcxczRow pick_ycxcz_row() {
  return have_avx2() ? ycxcz_row_avx2 : ycxcz_row_baseline;
}

struct Kernels {
  // Colour: channel c is the sum over its terms of weight * separable(g, g).
  struct Term {
    cv::Mat g;
    float weight;
    cv::Mat row, col;  // 1 x n and n x 1 (weight folded into col) for the two passes
  };
  std::array<std::vector<Term>, 3> colour;
  cv::Mat gauss, edge, point;  // feature detection, 1-D
  // Row kernels, and column kernels scaled by 1/116 (the achromatic normalisation).
  cv::Mat gauss_row, edge_row, point_row, gauss_col, edge_col, point_col;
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
    for (auto& [g, mass] : raw)
      k.colour[c].push_back({g, mass / total, g.reshape(1, 1).clone(), g * (mass / total)});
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
  k.gauss_row = k.gauss.reshape(1, 1).clone();
  k.edge_row = k.edge.reshape(1, 1).clone();
  k.point_row = k.point.reshape(1, 1).clone();
  k.gauss_col = k.gauss / 116.0f;
  k.edge_col = k.edge / 116.0f;
  k.point_col = k.point / 116.0f;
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
  static const YcxczRow ycxcz_row = pick_ycxcz_row();
  Planes p{cv::Mat(rgba.size(), CV_32F), cv::Mat(rgba.size(), CV_32F),
           cv::Mat(rgba.size(), CV_32F)};
  for (int r = 0; r < rgba.rows; ++r) {
    const uint8_t* s = rgba.ptr<uint8_t>(r);
    float *py = p.y.ptr<float>(r), *px = p.cx.ptr<float>(r), *pz = p.cz.ptr<float>(r);
    ycxcz_row(s, rgba.cols, lut.data(), py, px, pz);
  }
  return p;
}

// One-dimensional passes over a region of interest. OpenCV reads a ROI's neighbours from the
// parent matrix, and so does filter_pass, so the replicate border applies only where the parent
// (the span grown by the margin, clamped to the image) ends at the image's edge: each output
// pixel sees exactly the neighbourhood the whole-frame filter would, and only the wanted pixels
// are computed.
cv::Mat hpass(const cv::Mat& plane, const cv::Rect& roi, const cv::Mat& row_kernel) {
  return filter_pass(plane, roi, row_kernel, cv::BORDER_REPLICATE);
}

cv::Mat vpass(const cv::Mat& plane, const cv::Rect& roi, const cv::Mat& col_kernel) {
  return hpass(plane, roi, col_kernel);
}

// The filtered planes of one image over the inner span: CSF-filtered Y, Cx, Cz, and the x/y
// responses of the edge and point detectors on the normalised achromatic channel.
struct Filtered {
  cv::Mat y, cx, cz, ex, ey, px, py;
};

Filtered filter_span(const Planes& p, const Kernels& k, const cv::Rect& cols,
                     const cv::Rect& rows) {
  Filtered f;
  // A channel's CSF terms' horizontal passes read the plane once (filter_passes); `extra` are
  // more horizontal kernels over the same plane, whose passes are returned.
  auto csf = [&](const cv::Mat& plane, int c, std::vector<cv::Mat> extra = {}) {
    const auto& terms = k.colour[c];
    std::vector<cv::Mat> kernels;
    for (const auto& t : terms) kernels.push_back(t.row);
    kernels.insert(kernels.end(), extra.begin(), extra.end());
    std::vector<cv::Mat> h = filter_passes(plane, cols, kernels, cv::BORDER_REPLICATE);
    cv::Mat out = vpass(h[0], rows, terms[0].col);
    for (size_t t = 1; t < terms.size(); ++t) out += vpass(h[t], rows, terms[t].col);
    h.erase(h.begin(), h.begin() + terms.size());
    return std::pair{out, h};
  };
  // The detectors' positive and negative weights cancel, so filtering Y instead of
  // (Y + 16) / 116 and folding 1/116 into the column kernels gives the same responses. Y's
  // CSF (one term) and the three detectors' horizontal passes read Y together, and the
  // Gaussian's horizontal pass is shared by the y responses, whose vertical passes read it
  // together.
  auto [y, detect] = csf(p.y, 0, {k.gauss_row, k.edge_row, k.point_row});
  f.y = y;
  f.cx = csf(p.cx, 1).first;
  f.cz = csf(p.cz, 2).first;
  const cv::Mat &hg = detect[0], &he = detect[1], &hp = detect[2];
  f.ex = vpass(he, rows, k.gauss_col);
  f.px = vpass(hp, rows, k.gauss_col);
  std::vector<cv::Mat> gy =
      filter_passes(hg, rows, {k.edge_col, k.point_col}, cv::BORDER_REPLICATE);
  f.ey = gy[0];
  f.py = gy[1];
  return f;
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
  static const FlipRow flip_row = pick_flip_row();
  // Pixels farther than the widest kernel radius from any change have error exactly 0; inside
  // a dirty tile most pixels are such, so the per-pixel colour maths is skipped for them. The
  // mask of pixels near a change is dilated per span (a ROI of `changed`, whose neighbours
  // OpenCV reads from the whole mask), not over the frame.
  const cv::Mat near_element =
      cv::getStructuringElement(cv::MORPH_RECT, {2 * k.margin + 1, 2 * k.margin + 1});
  // Weighted percentiles from a fine histogram: sorting every error would cost more than FLIP.
  constexpr int kBins = 4096;
  std::vector<double> weight(kBins, 0.0);
  double total = 0;
  float peak = 0;
  // Spans of 256 px keep each float plane near 90 KiB at ppd 67.
  for_each_dirty_span(ref.size(), changed, k.margin, 256, [&](cv::Rect inner, cv::Rect outer) {
    const Planes pr = to_ycxcz(ref(outer), lut), ps = to_ycxcz(sub(outer), lut);
    const int ox = inner.x - outer.x, oy = inner.y - outer.y;
    const cv::Rect cols(ox, 0, inner.width, outer.height), rows(0, oy, inner.width, inner.height);
    const Filtered fr = filter_span(pr, k, cols, rows), fs = filter_span(ps, k, cols, rows);
    cv::Mat near;
    if (!changed.empty()) cv::dilate(changed(inner), near, near_element);
    std::vector<float> err_row(inner.width);
    float* err = err_row.data();
    for (int r = 0; r < inner.height; ++r) {
      const float *p_ry = fr.y.ptr<float>(r), *p_rx = fr.cx.ptr<float>(r),
                  *p_rz = fr.cz.ptr<float>(r), *p_sy = fs.y.ptr<float>(r),
                  *p_sx = fs.cx.ptr<float>(r), *p_sz = fs.cz.ptr<float>(r);
      const float *p_rex = fr.ex.ptr<float>(r), *p_rey = fr.ey.ptr<float>(r),
                  *p_rpx = fr.px.ptr<float>(r), *p_rpy = fr.py.ptr<float>(r);
      const float *p_sex = fs.ex.ptr<float>(r), *p_sey = fs.ey.ptr<float>(r),
                  *p_spx = fs.px.ptr<float>(r), *p_spy = fs.py.ptr<float>(r);
      const uint8_t* keep = near.empty() ? nullptr : near.ptr<uint8_t>(r);
      // Only the stretch of the row near a change can have an error; elsewhere it is 0.
      int lo = 0, hi = inner.width;
      if (keep) {
        while (lo < hi && !keep[lo]) ++lo;
        while (hi > lo && !keep[hi - 1]) --hi;
      }
      flip_row(p_ry + lo, p_rx + lo, p_rz + lo, p_sy + lo, p_sx + lo, p_sz + lo, p_rex + lo,
               p_rey + lo, p_rpx + lo, p_rpy + lo, p_sex + lo, p_sey + lo, p_spx + lo, p_spy + lo,
               hi - lo, k.cmax, err + lo);
      float* out = want_map ? res.map.ptr<float>(inner.y + r) + inner.x : nullptr;
      for (int i = lo; i < hi; ++i) {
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
