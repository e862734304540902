#include "harness/compare/shape.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
#include <opencv2/imgproc.hpp>
#include <unordered_map>
#include <vector>

namespace glgrade::compare {
namespace {

#ifdef __SSE2__
// 1 in each byte of v that is not zero, else 0; and those bytes summed into the two 64-bit
// lanes of acc (psadbw): the counting loops below take sixteen bytes per step, where GCC's
// own vectorisation of `c += a[i] != 0` uses 32-bit counters, a quarter of the lanes.
inline __m128i ones_where_set(__m128i v) {
  return _mm_andnot_si128(_mm_cmpeq_epi8(v, _mm_setzero_si128()), _mm_set1_epi8(1));
}
inline __m128i add_bytes(__m128i acc, __m128i ones) {
  return _mm_add_epi64(acc, _mm_sad_epu8(ones, _mm_setzero_si128()));
}
inline int64_t total(__m128i acc) {
  return _mm_cvtsi128_si64(acc) + _mm_cvtsi128_si64(_mm_unpackhi_epi64(acc, acc));
}
inline __m128i load16(const uint8_t* p) {
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
}
#endif

}  // namespace

std::array<int, 3> detect_background(const cv::Mat& rgba) {
  if (rgba.empty()) return {0, 0, 0};
  std::unordered_map<uint32_t, int> votes;
  auto vote = [&](int y, int x) {
    const uint8_t* p = rgba.ptr<uint8_t>(y) + 4 * x;
    ++votes[uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16];
  };
  for (int x = 0; x < rgba.cols; ++x) {
    vote(0, x);
    if (rgba.rows > 1) vote(rgba.rows - 1, x);
  }
  for (int y = 1; y + 1 < rgba.rows; ++y) {
    vote(y, 0);
    if (rgba.cols > 1) vote(y, rgba.cols - 1);
  }
  // Ties go to the darker colour so the result does not depend on hash order.
  auto best = std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second < b.second : a.first > b.first;
  });
  const uint32_t c = best->first;
  return {int(c & 255), int(c >> 8 & 255), int(c >> 16 & 255)};
}

cv::Mat foreground_mask(const cv::Mat& rgba, const std::array<int, 3>& bg, int threshold,
                        const cv::Mat& care) {
  cv::Mat fg(rgba.size(), CV_8U);
  // A channel is far from the background when it lies outside [bg - t, bg + t]; alpha never
  // counts (its bounds are [0, 255]).
  uint8_t lo[4], hi[4];
  for (int c = 0; c < 3; ++c) {
    lo[c] = uint8_t(std::clamp(bg[c] - threshold, 0, 255));
    hi[c] = uint8_t(std::clamp(bg[c] + threshold, 0, 255));
  }
  lo[3] = 0;
  hi[3] = 255;
#ifdef __SSE2__
  uint32_t lo32, hi32;
  std::memcpy(&lo32, lo, 4);
  std::memcpy(&hi32, hi, 4);
  const __m128i vlo = _mm_set1_epi32(int(lo32)), vhi = _mm_set1_epi32(int(hi32));
#endif
  for (int y = 0; y < rgba.rows; ++y) {
    const uint8_t* p = rgba.ptr<uint8_t>(y);
    uint8_t* o = fg.ptr<uint8_t>(y);
    int x = 0;
#ifdef __SSE2__
    // 16 pixels at a time: saturating differences are non-zero exactly where a byte leaves
    // its bounds, then each pixel's word collapses to one byte.
    const __m128i zero = _mm_setzero_si128();
    for (; x + 16 <= rgba.cols; x += 16) {
      __m128i w[4];
      for (int k = 0; k < 4; ++k) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 4 * x + 16 * k));
        const __m128i out = _mm_or_si128(_mm_subs_epu8(v, vhi), _mm_subs_epu8(vlo, v));
        w[k] = _mm_cmpeq_epi32(out, zero);  // all ones where the pixel is background
      }
      const __m128i bytes =
          _mm_packs_epi16(_mm_packs_epi32(w[0], w[1]), _mm_packs_epi32(w[2], w[3]));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(o + x),
                       _mm_andnot_si128(bytes, _mm_set1_epi8(-1)));
    }
#endif
    for (; x < rgba.cols; ++x) {
      const uint8_t* q = p + 4 * x;
      bool far = false;
      for (int c = 0; c < 3; ++c) far |= q[c] < lo[c] || q[c] > hi[c];
      o[x] = far ? 255 : 0;
    }
  }
  if (!care.empty()) cv::bitwise_and(fg, care != 0, fg);
  return fg;
}

double iou(const cv::Mat& a, const cv::Mat& b) {
  CV_Assert(a.type() == CV_8U && b.type() == CV_8U && a.size() == b.size());
  // Counted in place: two frame-sized temporaries would page-fault on every call when glibc
  // returns them to the kernel.
  int64_t both = 0, any = 0;
  for (int y = 0; y < a.rows; ++y) {
    const uint8_t *p = a.ptr<uint8_t>(y), *q = b.ptr<uint8_t>(y);
    int x = 0;
#ifdef __SSE2__
    __m128i vb = _mm_setzero_si128(), va = _mm_setzero_si128();
    for (; x + 16 <= a.cols; x += 16) {
      const __m128i u = load16(p + x), v = load16(q + x);
      vb = add_bytes(vb, ones_where_set(_mm_and_si128(u, v)));
      va = add_bytes(va, ones_where_set(_mm_or_si128(u, v)));
    }
    both += total(vb);
    any += total(va);
#endif
    for (; x < a.cols; ++x) {
      both += (p[x] & q[x]) != 0;
      any += (p[x] | q[x]) != 0;
    }
  }
  return any == 0 ? 1.0 : double(both) / double(any);
}

cv::Mat unshift(const cv::Mat& image, int dx, int dy, const cv::Scalar& fill) {
  cv::Mat out(image.size(), image.type());
  const cv::Rect all(0, 0, image.cols, image.rows);
  const cv::Rect src = all & cv::Rect(dx, dy, image.cols, image.rows);
  if (src.area() == 0) {
    out.setTo(fill);
    return out;
  }
  const cv::Rect dst = src - cv::Point(dx, dy);
  image(src).copyTo(out(dst));
  // Fill only the uncovered strips: above, below, left and right of dst.
  const int bottom = dst.y + dst.height, right = dst.x + dst.width;
  out(cv::Rect(0, 0, out.cols, dst.y)).setTo(fill);
  out(cv::Rect(0, bottom, out.cols, out.rows - bottom)).setTo(fill);
  out(cv::Rect(0, dst.y, dst.x, dst.height)).setTo(fill);
  out(cv::Rect(right, dst.y, out.cols - right, dst.height)).setTo(fill);
  return out;
}

namespace {

// Bytes that differ between a and b, and non-zero bytes of a.
int count_different(const uint8_t* a, const uint8_t* b, int n) {
  int64_t c = 0;
  int i = 0;
#ifdef __SSE2__
  __m128i sum = _mm_setzero_si128();
  for (; i + 16 <= n; i += 16) {
    const __m128i eq = _mm_cmpeq_epi8(load16(a + i), load16(b + i));
    sum = add_bytes(sum, _mm_andnot_si128(eq, _mm_set1_epi8(1)));
  }
  c = total(sum);
#endif
  for (; i < n; ++i) c += a[i] != b[i];
  return int(c);
}

int count_set(const uint8_t* a, int n) {
  int64_t c = 0;
  int i = 0;
#ifdef __SSE2__
  __m128i sum = _mm_setzero_si128();
  for (; i + 16 <= n; i += 16) sum = add_bytes(sum, ones_where_set(load16(a + i)));
  c = total(sum);
#endif
  for (; i < n; ++i) c += a[i] != 0;
  return int(c);
}

// Pixels where fg_ref(p) != fg_sub(p + d), counted over the union of both foregrounds.
// sub_total: foreground pixels of fg_sub in box_sub. Counted in place, without shifted copies:
// the hill-climb below scores a few dozen shifts.
int64_t disagreement(const cv::Mat& fg_ref, const cv::Mat& fg_sub, const cv::Rect& box_ref,
                     const cv::Rect& box_sub, cv::Point d, int64_t sub_total) {
  const cv::Rect all(0, 0, fg_ref.cols, fg_ref.rows);
  const cv::Rect u = (box_ref | (box_sub - d)) & all;
  if (u.area() == 0) return 0;
  // Columns of u whose shifted position lies in the frame; elsewhere the shifted mask is 0.
  const int x0 = std::max(u.x, -d.x), x1 = std::min(u.x + u.width, fg_ref.cols - d.x);
  int64_t differ = 0, kept = 0;
  for (int y = u.y; y < u.y + u.height; ++y) {
    const uint8_t* a = fg_ref.ptr<uint8_t>(y);
    const int sy = y + d.y;
    if (sy < 0 || sy >= fg_sub.rows || x1 <= x0) {
      differ += count_set(a + u.x, u.width);
      continue;
    }
    const uint8_t* b = fg_sub.ptr<uint8_t>(sy) + d.x;
    differ += count_set(a + u.x, x0 - u.x) + count_different(a + x0, b + x0, x1 - x0) +
              count_set(a + x1, u.x + u.width - x1);
    kept += count_set(b + x0, x1 - x0);
  }
  // Submitted foreground that the shift pushes out of the frame still disagrees.
  return differ + (sub_total - kept);
}

struct Centroid {
  double x, y;
};

// Centroid of a binary mask's non-zero pixels inside box (which holds all of them). Integer
// sums, so exactly what cv::moments(mask, true) gives, without its higher-order terms.
Centroid centroid(const cv::Mat& mask, const cv::Rect& box) {
  int64_t n = 0, sx = 0, sy = 0;
  for (int y = box.y; y < box.y + box.height; ++y) {
    const uint8_t* p = mask.ptr<uint8_t>(y);
    int count = 0;
    int64_t xs = 0;
    for (int x = box.x; x < box.x + box.width; ++x) {
      const int on = p[x] != 0;
      count += on;
      xs += on * x;
    }
    n += count;
    sx += xs;
    sy += int64_t(count) * y;
  }
  return {double(sx) / double(n), double(sy) / double(n)};
}

}  // namespace

Offset estimate_offset(const cv::Mat& fg_ref, const cv::Mat& fg_sub, int max_offset) {
  Offset best;
  const cv::Rect box_ref = cv::boundingRect(fg_ref), box_sub = cv::boundingRect(fg_sub);
  const int64_t sub_total = box_sub.area() ? cv::countNonZero(fg_sub(box_sub)) : 0;
  best.disagreement_at_zero = disagreement(fg_ref, fg_sub, box_ref, box_sub, {0, 0}, sub_total);
  best.disagreement_at_offset = best.disagreement_at_zero;
  if (max_offset == 0 || box_ref.area() == 0 || box_sub.area() == 0 ||
      best.disagreement_at_zero == 0) {
    return best;
  }
  // Coarse guesses: phase correlation of downsampled masks, and the centroid displacement
  // (robust when the drawing is small against an empty frame).
  std::vector<cv::Point> guesses;
  const Centroid cr = centroid(fg_ref, box_ref), cs = centroid(fg_sub, box_sub);
  guesses.emplace_back(cvRound(cs.x - cr.x), cvRound(cs.y - cr.y));
  if (fg_ref.cols >= 32 && fg_ref.rows >= 32) {
    const int f = (fg_ref.cols >= 256 && fg_ref.rows >= 256) ? 4 : 1;
    cv::Mat a, b, af, bf;
    cv::resize(fg_ref, a, cv::Size(fg_ref.cols / f, fg_ref.rows / f), 0, 0, cv::INTER_AREA);
    cv::resize(fg_sub, b, a.size(), 0, 0, cv::INTER_AREA);
    a.convertTo(af, CV_32F);
    b.convertTo(bf, CV_32F);
    const cv::Point2d p = cv::phaseCorrelate(af, bf);
    guesses.emplace_back(cvRound(p.x * f), cvRound(p.y * f));
  }
  // Hill-climb from the better guess. Candidates just past max_offset are scored too, so a
  // shift beyond the range is recognised as such instead of being clamped to its edge.
  const int limit = max_offset + 2;
  auto score = [&](cv::Point d) {
    if (std::abs(d.x) > limit || std::abs(d.y) > limit) return INT64_MAX;
    return disagreement(fg_ref, fg_sub, box_ref, box_sub, d, sub_total);
  };
  auto consider = [&](cv::Point d, int64_t cost) {
    const bool closer = std::abs(d.x) + std::abs(d.y) < std::abs(best.dx) + std::abs(best.dy);
    if (cost < best.disagreement_at_offset || (cost == best.disagreement_at_offset && closer)) {
      best.dx = d.x;
      best.dy = d.y;
      best.disagreement_at_offset = cost;
      return true;
    }
    return false;
  };
  for (const cv::Point g : guesses) consider(g, score(g));
  for (int step = 0; step < 4 * limit; ++step) {
    const cv::Point centre(best.dx, best.dy);
    bool moved = false;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx || dy)
          moved |= consider(centre + cv::Point(dx, dy), score(centre + cv::Point(dx, dy)));
      }
    }
    if (!moved) break;
  }
  const bool in_range = std::abs(best.dx) <= max_offset && std::abs(best.dy) <= max_offset;
  if (!in_range || 10 * best.disagreement_at_offset > 9 * best.disagreement_at_zero) {
    best.dx = best.dy = 0;
    best.disagreement_at_offset = best.disagreement_at_zero;
  }
  return best;
}

ShapeAnalysis analyse_shape(const cv::Mat& fg_ref, const cv::Mat& fg_sub) {
  ShapeAnalysis s;
  s.bbox_ref = cv::boundingRect(fg_ref);
  s.bbox_sub = cv::boundingRect(fg_sub);
  if (s.bbox_ref.area() == 0 || s.bbox_sub.area() == 0) return s;
  s.scale_x = double(s.bbox_sub.width) / s.bbox_ref.width;
  s.scale_y = double(s.bbox_sub.height) / s.bbox_ref.height;
  const cv::Mat r = fg_ref(s.bbox_ref);
  cv::Mat t, flipped;
  cv::resize(fg_sub(s.bbox_sub), t, r.size(), 0, 0, cv::INTER_NEAREST);
  s.iou_normalized = iou(r, t);
  cv::flip(t, flipped, 1);
  s.iou_mirror_h = iou(r, flipped);
  cv::flip(t, flipped, 0);
  s.iou_mirror_v = iou(r, flipped);
  return s;
}

}  // namespace glgrade::compare
