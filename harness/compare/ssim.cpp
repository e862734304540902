#include "harness/compare/ssim.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "harness/compare/filter.h"
#include "harness/compare/tiles.h"

namespace glgrade::compare {
namespace {

constexpr int kRadius = 5;       // 11x11 window
constexpr float kC1 = 6.5025f;   // (0.01 * 255)^2
constexpr float kC2 = 58.5225f;  // (0.03 * 255)^2

cv::Mat rgb_float(const cv::Mat& rgba) {
  cv::Mat rgb, f;
  cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
  rgb.convertTo(f, CV_32F);
  return f;
}

// Blurs the region of interest of m only, by a horizontal then a vertical pass. filter_pass
// reads a ROI's neighbours from the parent matrix (the span grown by the window radius, clamped
// to the image), as OpenCV does, so the reflect-101 border applies only at the image's own
// edges, as for the whole frame. Two one-dimensional passes beat GaussianBlur's separable
// engine here.
cv::Mat blur(const cv::Mat& m, const cv::Rect& roi) {
  static const cv::Mat col = cv::getGaussianKernel(11, 1.5, CV_32F), row = col.t();
  const cv::Mat h =
      filter_pass(m, cv::Rect(roi.x, 0, roi.width, m.rows), row, cv::BORDER_REFLECT_101);
  return filter_pass(h, cv::Rect(0, roi.y, roi.width, roi.height), col, cv::BORDER_REFLECT_101);
}

// SSIM of n values (interleaved channels) from the blurred moments.
void ssim_values(const float* __restrict mx, const float* __restrict my, const float* __restrict xx,
                 const float* __restrict yy, const float* __restrict xy, int n,
                 float* __restrict s) {
  for (int k = 0; k < n; ++k) {
    const float mxy = mx[k] * my[k];
    const float mx2 = mx[k] * mx[k], my2 = my[k] * my[k];
    const float num = (2 * mxy + kC1) * (2 * (xy[k] - mxy) + kC2);
    const float den = (mx2 + my2 + kC1) * ((xx[k] - mx2) + (yy[k] - my2) + kC2);
    s[k] = num / den;
  }
}

}  // namespace

SsimResult ssim_rgb(const cv::Mat& ref, const cv::Mat& sub, const cv::Mat& changed, bool want_map) {
  CV_Assert(ref.type() == CV_8UC4 && sub.type() == CV_8UC4 && ref.size() == sub.size());
  SsimResult res;
  if (ref.empty()) return res;
  if (want_map) res.map = cv::Mat(ref.size(), CV_32F, cv::Scalar(1.0f));
  // Start from "every pixel is 1" and replace the contribution of the visited spans.
  const double n = double(ref.total());
  std::array<double, 3> sum{n, n, n};
  // 138 x 74 px of 3-channel float = 120 KiB per temporary.
  for_each_dirty_span(ref.size(), changed, kRadius, 128, [&](cv::Rect inner, cv::Rect outer) {
    const cv::Mat x = rgb_float(ref(outer)), y = rgb_float(sub(outer));
    const cv::Rect roi(inner.tl() - outer.tl(), inner.size());
    const cv::Mat mx = blur(x, roi), my = blur(y, roi);
    const cv::Mat sxx = blur(x.mul(x), roi), syy = blur(y.mul(y), roi), sxy = blur(x.mul(y), roi);
    std::vector<float> values(3 * size_t(inner.width));
    float* v = values.data();
    for (int r = 0; r < inner.height; ++r) {
      ssim_values(mx.ptr<float>(r), my.ptr<float>(r), sxx.ptr<float>(r), syy.ptr<float>(r),
                  sxy.ptr<float>(r), 3 * inner.width, v);
      float* out = want_map ? res.map.ptr<float>(inner.y + r) + inner.x : nullptr;
      double acc[3] = {0, 0, 0};
      for (int i = 0; i < inner.width; ++i) {
        acc[0] += v[3 * i];
        acc[1] += v[3 * i + 1];
        acc[2] += v[3 * i + 2];
        if (out) out[i] = std::min({v[3 * i], v[3 * i + 1], v[3 * i + 2], 1.0f});
      }
      for (int c = 0; c < 3; ++c) sum[c] += acc[c] - inner.width;
    }
  });
  for (int c = 0; c < 3; ++c) res.channel[c] = sum[c] / n;
  res.mean = (res.channel[0] + res.channel[1] + res.channel[2]) / 3.0;
  return res;
}

}  // namespace glgrade::compare
