#include "harness/compare/ssim.h"

#include <opencv2/imgproc.hpp>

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

cv::Mat blur(const cv::Mat& m) {
  cv::Mat out;
  cv::GaussianBlur(m, out, cv::Size(11, 11), 1.5, 1.5, cv::BORDER_REFLECT_101);
  return out;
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
    const cv::Mat mx = blur(x), my = blur(y);
    const cv::Mat sxx = blur(x.mul(x)), syy = blur(y.mul(y)), sxy = blur(x.mul(y));
    const int ox = inner.x - outer.x, oy = inner.y - outer.y;
    for (int r = 0; r < inner.height; ++r) {
      const float* pmx = mx.ptr<float>(oy + r) + 3 * ox;
      const float* pmy = my.ptr<float>(oy + r) + 3 * ox;
      const float* pxx = sxx.ptr<float>(oy + r) + 3 * ox;
      const float* pyy = syy.ptr<float>(oy + r) + 3 * ox;
      const float* pxy = sxy.ptr<float>(oy + r) + 3 * ox;
      float* out = want_map ? res.map.ptr<float>(inner.y + r) + inner.x : nullptr;
      double acc[3] = {0, 0, 0};
      for (int i = 0; i < inner.width; ++i) {
        float lowest = 1.0f;
        for (int c = 0; c < 3; ++c) {
          const int k = 3 * i + c;
          const float mxy = pmx[k] * pmy[k];
          const float mx2 = pmx[k] * pmx[k], my2 = pmy[k] * pmy[k];
          const float num = (2 * mxy + kC1) * (2 * (pxy[k] - mxy) + kC2);
          const float den = (mx2 + my2 + kC1) * ((pxx[k] - mx2) + (pyy[k] - my2) + kC2);
          const float s = num / den;
          acc[c] += s;
          lowest = std::min(lowest, s);
        }
        if (out) out[i] = lowest;
      }
      for (int c = 0; c < 3; ++c) sum[c] += acc[c] - inner.width;
    }
  });
  for (int c = 0; c < 3; ++c) res.channel[c] = sum[c] / n;
  res.mean = (res.channel[0] + res.channel[1] + res.channel[2]) / 3.0;
  return res;
}

}  // namespace glgrade::compare
