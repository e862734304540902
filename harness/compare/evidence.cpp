#include "harness/compare/evidence.h"

#include <algorithm>
#include <cstring>
#include <opencv2/imgproc.hpp>

namespace glgrade::compare {
namespace {

// cv::Mat(size, CV_8UC4, Scalar) fills a 4-channel image through a generic per-element path:
// ~5 ms for the 2408x620 side-by-side canvas, against ~0.2 ms for this.
cv::Mat filled(cv::Size size, const cv::Vec4b& colour) {
  cv::Mat m(size, CV_8UC4);
  uint32_t word;
  std::memcpy(&word, colour.val, 4);
  for (int y = 0; y < m.rows; ++y) std::fill_n(m.ptr<uint32_t>(y), m.cols, word);
  return m;
}

}  // namespace

cv::Mat render_diff(const cv::Mat& ref, const cv::Mat& error, const cv::Mat& fg_ref,
                    const cv::Mat& fg_sub) {
  cv::Mat out(ref.size(), CV_8UC4);
  for (int y = 0; y < ref.rows; ++y) {
    const uint8_t* p = ref.ptr<uint8_t>(y);
    const uint8_t *e = error.ptr<uint8_t>(y), *a = fg_ref.ptr<uint8_t>(y),
                  *b = fg_sub.ptr<uint8_t>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 0; x < ref.cols; ++x, p += 4, o += 4) {
      uint8_t r, g, bl;
      if (!e[x]) {
        // Light grey keeps the drawing recognisable without competing with the marks.
        const int luma = (54 * p[0] + 183 * p[1] + 19 * p[2]) >> 8;
        r = g = bl = uint8_t(160 + luma * 90 / 255);
      } else if (a[x] && !b[x]) {
        r = 0, g = 90, bl = 255;  // missing
      } else if (!a[x] && b[x]) {
        r = 0, g = 170, bl = 0;  // extra
      } else {
        r = 230, g = 0, bl = 0;  // colour differs
      }
      o[0] = r, o[1] = g, o[2] = bl, o[3] = 255;
    }
  }
  return out;
}

cv::Mat render_heatmap(const cv::Mat& flip_map) {
  cv::Mat eight, bgr, rgba;
  flip_map.convertTo(eight, CV_8U, 255.0);
  cv::applyColorMap(eight, bgr, cv::COLORMAP_MAGMA);
  cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
  return rgba;
}

cv::Mat render_side_by_side(const cv::Mat& ref, const cv::Mat& sub, const cv::Mat& diff) {
  constexpr int kGap = 4, kCaption = 20;
  const cv::Mat panels[] = {ref, sub, diff};
  const char* captions[] = {"reference / referinta", "submitted / trimis", "diff / diferente"};
  int width = 0, height = 0, count = 0;
  for (const cv::Mat& p : panels) {
    if (p.empty()) continue;
    width += (count++ ? kGap : 0) + std::max(p.cols, 1);
    height = std::max(height, p.rows);
  }
  if (count == 0) return {};
  cv::Mat out = filled({width, height + kCaption}, {96, 96, 96, 255});
  int x = 0;
  for (int i = 0; i < 3; ++i) {
    const cv::Mat& p = panels[i];
    if (p.empty()) continue;
    p.copyTo(out(cv::Rect(x, kCaption, p.cols, p.rows)));
    // Captions are clipped to the panel so tiny frames do not smear text over neighbours.
    cv::Mat band = out(cv::Rect(x, 0, p.cols, kCaption));
    cv::putText(band, captions[i], {3, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(255, 255, 255, 255), 1, cv::LINE_AA);
    x += p.cols + kGap;
  }
  return out;
}

}  // namespace glgrade::compare
