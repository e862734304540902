#include "harness/compare/filter.h"

#include <algorithm>
#include <cstring>
#include <opencv2/imgproc.hpp>

namespace glgrade::compare {

bool filter_has_avx512() {
#ifdef GLGRADE_FILTER_AVX512
  static const bool yes = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") != 0;
  }();
  return yes;
#else
  return false;
#endif
}

cv::Mat filter_pass(const cv::Mat& image, const cv::Rect& roi, const cv::Mat& kernel, int border) {
  return std::move(filter_passes(image, roi, {kernel}, border)[0]);
}

#ifdef GLGRADE_FILTER_AVX512
namespace {

void fast_passes(const cv::Mat& image, const cv::Rect& roi, const std::vector<cv::Mat>& kernels,
                 int border, bool horizontal, int radius, std::vector<cv::Mat>& out) {
  const int count = int(kernels.size());
  // OpenCV reads a view's neighbours from the matrix it is a view of: so do we.
  cv::Size whole;
  cv::Point offset;
  image.locateROI(whole, offset);
  cv::Mat parent = image;
  parent.adjustROI(offset.y, whole.height - offset.y - image.rows, offset.x,
                   whole.width - offset.x - image.cols);
  const cv::Rect r = roi + offset;
  CV_Assert((r & cv::Rect(0, 0, parent.cols, parent.rows)) == r);

  // The offsets some kernel has a non-zero tap at: OpenCV leaves zero taps out of the chain
  // (the edge detector's centre is one).
  std::vector<int> shift;
  std::vector<float> w;
  std::vector<uint8_t> use;
  for (int d = -radius; d <= radius; ++d) {
    uint8_t bits = 0;
    for (int j = 0; j < count; ++j) {
      const int rj = int(kernels[j].total()) / 2;
      if (std::abs(d) <= rj && kernels[j].ptr<float>(0)[d + rj] != 0) bits |= uint8_t(1 << j);
    }
    if (!bits) continue;
    shift.push_back(d);
    use.push_back(bits);
    for (int j = 0; j < count; ++j) {
      const int rj = int(kernels[j].total()) / 2;
      w.push_back(bits >> j & 1 ? kernels[j].ptr<float>(0)[d + rj] : 0.0f);
    }
  }
  const int cn = image.channels(), offsets = int(shift.size());
  std::vector<float*> rows(count);
  for (cv::Mat& o : out) {
    o.create(roi.size(), CV_MAKETYPE(CV_32F, cn));
    if (offsets == 0) o.setTo(0);
  }
  if (offsets == 0) return;
  std::vector<const float*> src(offsets);
  std::vector<float> padded;
  const bool inside = r.x - radius >= 0 && r.x + r.width + radius <= parent.cols;
  const size_t px = size_t(cn) * sizeof(float);
  for (int y = 0; y < r.height; ++y) {
    if (horizontal) {
      const float* row = parent.ptr<float>(r.y + y);
      const float* base = row + r.x * cn;
      if (!inside) {  // the row and its border, as OpenCV's engine builds it
        const int span = r.width + 2 * radius, x0 = r.x - radius;
        const int lo = std::max(0, -x0), hi = std::max(lo, std::min(span, parent.cols - x0));
        padded.resize(size_t(span) * cn);
        std::memcpy(padded.data() + size_t(lo) * cn, row + (x0 + lo) * cn, (hi - lo) * px);
        auto edge = [&](int j) {
          const int x = cv::borderInterpolate(x0 + j, parent.cols, border);
          std::memcpy(padded.data() + size_t(j) * cn, row + x * cn, px);
        };
        for (int j = 0; j < lo; ++j) edge(j);
        for (int j = hi; j < span; ++j) edge(j);
        base = padded.data() + radius * cn;
      }
      for (int t = 0; t < offsets; ++t) src[t] = base + shift[t] * cn;
    } else {
      for (int t = 0; t < offsets; ++t) {
        const int y_src = r.y + y + shift[t];
        const bool in = y_src >= 0 && y_src < parent.rows;
        src[t] = parent.ptr<float>(in ? y_src : cv::borderInterpolate(y_src, parent.rows, border)) +
                 r.x * cn;
      }
    }
    for (int j = 0; j < count; ++j) rows[j] = out[j].ptr<float>(y);
    filter_chain_avx512(src.data(), w.data(), use.data(), offsets, count, r.width * cn,
                        rows.data());
  }
}

}  // namespace
#endif

std::vector<cv::Mat> filter_passes(const cv::Mat& image, const cv::Rect& roi,
                                   const std::vector<cv::Mat>& kernels, int border) {
  const int count = int(kernels.size());
  CV_Assert(image.depth() == CV_32F && count >= 1 && count <= 4);
  CV_Assert(border == cv::BORDER_REPLICATE || border == cv::BORDER_REFLECT_101);
  const bool horizontal = kernels[0].rows == 1;
  int radius = 0;
  for (const cv::Mat& k : kernels) {
    CV_Assert(k.type() == CV_32F && k.isContinuous() && (horizontal ? k.rows == 1 : k.cols == 1) &&
              k.total() % 2 == 1);
    radius = std::max(radius, int(k.total()) / 2);
  }
  std::vector<cv::Mat> out(count);
#ifdef GLGRADE_FILTER_AVX512
  if (filter_has_avx512()) {
    fast_passes(image, roi, kernels, border, horizontal, radius, out);
    return out;
  }
#endif
  for (int j = 0; j < count; ++j)
    cv::filter2D(image(roi), out[j], CV_32F, kernels[j], cv::Point(-1, -1), 0, border);
  return out;
}

}  // namespace glgrade::compare
