#include "harness/compare/filter.h"

#include <algorithm>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <vector>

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
  CV_Assert(image.depth() == CV_32F && kernel.type() == CV_32F &&
            (kernel.rows == 1 || kernel.cols == 1) && kernel.total() % 2 == 1);
  CV_Assert(border == cv::BORDER_REPLICATE || border == cv::BORDER_REFLECT_101);
  cv::Mat out;
  if (!filter_has_avx512()) {
    cv::filter2D(image(roi), out, CV_32F, kernel, cv::Point(-1, -1), 0, border);
    return out;
  }
#ifdef GLGRADE_FILTER_AVX512
  // OpenCV reads a view's neighbours from the matrix it is a view of: so do we.
  cv::Size whole;
  cv::Point offset;
  image.locateROI(whole, offset);
  cv::Mat parent = image;
  parent.adjustROI(offset.y, whole.height - offset.y - image.rows, offset.x,
                   whole.width - offset.x - image.cols);
  const cv::Rect r = roi + offset;
  CV_Assert((r & cv::Rect(0, 0, parent.cols, parent.rows)) == r);

  const int cn = image.channels(), radius = int(kernel.total()) / 2;
  const bool horizontal = kernel.rows == 1;
  const float* k = kernel.ptr<float>(0);
  // OpenCV leaves zero taps out of the chain (the edge detector's centre is one).
  std::vector<float> w;
  std::vector<int> shift;
  for (int t = 0; t < int(kernel.total()); ++t) {
    if (k[t] == 0) continue;
    w.push_back(k[t]);
    shift.push_back(t - radius);
  }
  const int taps = int(w.size());
  out.create(roi.size(), CV_MAKETYPE(CV_32F, cn));
  if (taps == 0) {
    out.setTo(0);
    return out;
  }
  std::vector<const float*> src(taps);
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
      for (int t = 0; t < taps; ++t) src[t] = base + shift[t] * cn;
    } else {
      for (int t = 0; t < taps; ++t) {
        const int y_src = cv::borderInterpolate(r.y + y + shift[t], parent.rows, border);
        src[t] = parent.ptr<float>(y_src) + r.x * cn;
      }
    }
    filter_chain_avx512(src.data(), w.data(), taps, r.width * cn, out.ptr<float>(y));
  }
#endif
  return out;
}

}  // namespace glgrade::compare
