#include "harness/compare/filter.h"

#include <algorithm>
#include <array>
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

// Kernels up to this radius take the AVX-512 path (FLIP's widest is 10 px at ppd 67, 31 at
// ppd 220); wider ones cv::filter2D.
constexpr int kMaxRadius = 64, kMaxOffsets = 2 * kMaxRadius + 4;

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

  // A vertical pass computes `group` output rows per call, so each input row loaded serves all
  // of them; a horizontal pass one. Chain g * count + j is output row y + g of kernel j.
  const int group = horizontal ? 1 : 4 / count;
  struct Plan {
    int offsets = 0;
    std::array<int, kMaxOffsets> shift;    // rows or columns from y some chain has a tap at
    std::array<float, 4 * kMaxOffsets> w;  // [offset][chain]
    std::array<uint8_t, kMaxOffsets> use;  // [offset]: bit per chain (OpenCV leaves zero taps out)
  };
  auto plan_for = [&](Plan& p, int rows_at_once) {
    const int chains = rows_at_once * count;
    for (int d = -radius; d <= radius + rows_at_once - 1; ++d) {
      uint8_t bits = 0;
      float* ws = &p.w[size_t(p.offsets) * chains];
      for (int g = 0; g < rows_at_once; ++g) {
        for (int j = 0; j < count; ++j) {
          const int rj = int(kernels[j].total()) / 2, tap = d - g + rj;
          const float v = tap < 0 || tap > 2 * rj ? 0.0f : kernels[j].ptr<float>(0)[tap];
          ws[g * count + j] = v;
          if (v != 0) bits |= uint8_t(1 << (g * count + j));
        }
      }
      if (!bits) continue;
      p.shift[p.offsets] = d;
      p.use[p.offsets++] = bits;
    }
  };
  // Plans for `group` rows at once and for the rows left at the bottom.
  Plan full, rest;
  plan_for(full, group);
  if (r.height % group) plan_for(rest, r.height % group);
  const int cn = image.channels();
  for (cv::Mat& o : out) {
    o.create(roi.size(), CV_MAKETYPE(CV_32F, cn));
    if (full.offsets == 0) o.setTo(0);
  }
  if (full.offsets == 0) return;
  std::array<const float*, kMaxOffsets> src;
  std::array<float*, 4> dst;
  std::vector<float> padded;
  const bool inside = r.x - radius >= 0 && r.x + r.width + radius <= parent.cols;
  const size_t px = size_t(cn) * sizeof(float);
  for (int y = 0; y < r.height;) {
    const int rows_at_once = std::min(group, r.height - y);
    const Plan& p = rows_at_once == group ? full : rest;
    const int offsets = p.offsets;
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
      for (int t = 0; t < offsets; ++t) src[t] = base + p.shift[t] * cn;
    } else {
      for (int t = 0; t < offsets; ++t) {
        const int y_src = r.y + y + p.shift[t];
        const bool in = y_src >= 0 && y_src < parent.rows;
        src[t] = parent.ptr<float>(in ? y_src : cv::borderInterpolate(y_src, parent.rows, border)) +
                 r.x * cn;
      }
    }
    for (int g = 0; g < rows_at_once; ++g)
      for (int j = 0; j < count; ++j) dst[g * count + j] = out[j].ptr<float>(y + g);
    filter_chain_avx512(src.data(), p.w.data(), p.use.data(), offsets, rows_at_once * count,
                        r.width * cn, dst.data());
    y += rows_at_once;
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
  if (filter_has_avx512() && radius <= kMaxRadius) {
    fast_passes(image, roi, kernels, border, horizontal, radius, out);
    return out;
  }
#endif
  for (int j = 0; j < count; ++j)
    cv::filter2D(image(roi), out[j], CV_32F, kernels[j], cv::Point(-1, -1), 0, border);
  return out;
}

}  // namespace glgrade::compare
