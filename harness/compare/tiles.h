// Both SSIM and FLIP are local: a pixel's value depends only on a window of radius `margin`.
// Where both images agree on that whole window SSIM is exactly 1 and FLIP exactly 0, so only
// tiles near changed pixels need filtering. This visits those tiles, merged into horizontal
// spans, with the span grown by `margin` (clamped to the image) as the filter input. Each span
// is trimmed to the bounding box of the pixels within `margin` of a change, so a span that a
// change only grazes costs little.
#pragma once

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace glgrade::compare {

// Tall tiles: a span's filter input is `margin` rows taller than the span, so short tiles
// would multiply the vertical overhead; the width is cheap to refine.
inline constexpr int kTileWidth = 32, kTileHeight = 64;

// fn(inner, outer): inner = pixels whose value is wanted, outer = inner grown by margin.
// changed: CV_8U, non-zero where the images differ; empty means "everything may differ".
// max_span: widest inner span, px. Callers size it so each per-span temporary stays below
// glibc's mmap threshold (128 KiB): big blocks are mapped and unmapped on every allocation,
// and on this kind of VM each first touch of a page costs ~10 us.
template <typename Fn>
void for_each_dirty_span(const cv::Size size, const cv::Mat& changed, int margin, int max_span,
                         Fn&& fn) {
  const cv::Rect image(0, 0, size.width, size.height);
  auto grow = [&](cv::Rect r) {
    return cv::Rect(r.x - margin, r.y - margin, r.width + 2 * margin, r.height + 2 * margin) &
           image;
  };
  for (int ty = 0; ty < size.height; ty += kTileHeight) {
    const int th = std::min(kTileHeight, size.height - ty);
    int span_start = -1;
    auto flush = [&](int end_x) {
      if (span_start < 0) return;
      cv::Rect inner(span_start, ty, end_x - span_start, th);
      span_start = -1;
      if (!changed.empty()) {
        // The pixels within margin of a change inside the span lie in the bounding box of the
        // changes that reach it, grown by margin.
        const cv::Rect reach = grow(inner), hit = cv::boundingRect(changed(reach));
        if (hit.area() == 0) return;
        inner = grow(hit + reach.tl()) & inner;
      }
      fn(inner, grow(inner));
    };
    for (int tx = 0; tx < size.width; tx += kTileWidth) {
      const cv::Rect tile(tx, ty, std::min(kTileWidth, size.width - tx), th);
      const bool dirty = changed.empty() || cv::countNonZero(changed(grow(tile))) > 0;
      if (!dirty || (span_start >= 0 && tx - span_start + kTileWidth > max_span)) flush(tx);
      if (dirty && span_start < 0) span_start = tx;
    }
    flush(size.width);
  }
}

}  // namespace glgrade::compare
