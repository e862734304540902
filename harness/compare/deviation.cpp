#include "harness/compare/deviation.h"

#include <algorithm>
#include <cstring>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace glgrade::compare {
namespace {

inline uint32_t load(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

struct Closeness {
  std::array<int, 4> thr;
  int channels;
#ifdef __SSE2__
  bool vector = false;  // vthr holds thr (255 where a channel is not compared)
  __m128i vthr = _mm_setzero_si128();
#endif
  bool operator()(const uint8_t* a, const uint8_t* b) const {
    for (int c = 0; c < channels; ++c) {
      if (std::abs(int(a[c]) - int(b[c])) > thr[c]) return false;
    }
    return true;
  }
};

#ifdef __SSE2__
// Bit i set when pixel i of the four at p is close to the pixel broadcast in q: every byte
// within its threshold (thr holds 255 for a channel that is not compared).
inline int close4(const uint8_t* p, __m128i q, __m128i thr) {
  const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  const __m128i d = _mm_or_si128(_mm_subs_epu8(v, q), _mm_subs_epu8(q, v));
  const __m128i ok = _mm_cmpeq_epi32(_mm_subs_epu8(d, thr), _mm_setzero_si128());
  return _mm_movemask_ps(_mm_castsi128_ps(ok));
}
#endif

// True when some pixel of `img` within the window around (x, y) is close to `px`.
bool found_near(const cv::Mat& img, int x, int y, int r, const uint8_t* px,
                const Closeness& close) {
  const int y0 = std::max(0, y - r), y1 = std::min(img.rows - 1, y + r);
  const int x0 = std::max(0, x - r), x1 = std::min(img.cols - 1, x + r);
#ifdef __SSE2__
  if (close.vector) {  // four window pixels per test
    const __m128i q = _mm_set1_epi32(int(load(px)));
    if (r == 1 && y0 == y - 1 && y1 == y + 1 && x0 == x - 1 && x + 3 <= img.cols) {
      // The default radius away from the edges: three rows of three, one load each.
      const size_t step = img.step;
      const uint8_t* p = img.ptr<uint8_t>(y) + 4 * x0;
      return ((close4(p - step, q, close.vthr) | close4(p, q, close.vthr) |
               close4(p + step, q, close.vthr)) &
              7) != 0;
    }
    for (int yy = y0; yy <= y1; ++yy) {
      const uint8_t* row = img.ptr<uint8_t>(yy);
      int xx = x0;
      for (; xx + 3 <= x1; xx += 4)
        if (close4(row + 4 * xx, q, close.vthr)) return true;
      if (xx > x1) continue;
      if (xx + 4 <= img.cols) {  // the last one to three, from a load that stays in the row
        if (close4(row + 4 * xx, q, close.vthr) & ((1 << (x1 - xx + 1)) - 1)) return true;
      } else {
        for (; xx <= x1; ++xx)
          if (close(px, row + 4 * xx)) return true;
      }
    }
    return false;
  }
#endif
  for (int yy = y0; yy <= y1; ++yy) {
    const uint8_t* row = img.ptr<uint8_t>(yy);
    for (int xx = x0; xx <= x1; ++xx) {
      if (close(px, row + 4 * xx)) return true;
    }
  }
  return false;
}

}  // namespace

DeviationResult deviation_compare(const cv::Mat& ref, const cv::Mat& sub,
                                  const std::array<int, 4>& threshold, int radius,
                                  bool compare_alpha, const cv::Mat& care) {
  CV_Assert(ref.type() == CV_8UC4 && sub.type() == CV_8UC4 && ref.size() == sub.size());
  CV_Assert(care.empty() || (care.type() == CV_8UC1 && care.size() == ref.size()));
  DeviationResult out;
  out.error = cv::Mat::zeros(ref.size(), CV_8U);
  out.changed = cv::Mat::zeros(ref.size(), CV_8U);
  const uint32_t lanes = compare_alpha ? 0xFFFFFFFFu : 0x00FFFFFFu;  // little-endian RGBA
  Closeness close{threshold, compare_alpha ? 4 : 3};
#ifdef __SSE2__
  const __m128i lane_mask = _mm_set1_epi32(int(lanes));
  // Thresholds a byte can hold (settings allow 0..255) are tested four pixels at a time.
  close.vector =
      std::all_of(threshold.begin(), threshold.end(), [](int t) { return t >= 0 && t <= 255; });
  if (close.vector) {
    uint8_t t[4];
    for (int c = 0; c < 4; ++c) t[c] = uint8_t(c < close.channels ? threshold[c] : 255);
    uint32_t t32;
    std::memcpy(&t32, t, 4);
    close.vthr = _mm_set1_epi32(int(t32));
  }
#endif
  for (int y = 0; y < ref.rows; ++y) {
    const uint8_t* a = ref.ptr<uint8_t>(y);
    const uint8_t* b = sub.ptr<uint8_t>(y);
    const uint8_t* m = care.empty() ? nullptr : care.ptr<uint8_t>(y);
    uint8_t* err = out.error.ptr<uint8_t>(y);
    uint8_t* chg = out.changed.ptr<uint8_t>(y);
    for (int x = 0; x < ref.cols; ++x) {
#ifdef __SSE2__
      // Most pixels of two renders of the same scene are bit-identical: skip 4 at a time, and
      // test the changed ones' closeness four at a time.
      if ((x & 3) == 0 && x + 4 <= ref.cols) {
        const __m128i va = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + 4 * x));
        const __m128i vb = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + 4 * x));
        const __m128i diff = _mm_and_si128(_mm_xor_si128(va, vb), lane_mask);
        const int same =
            _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(diff, _mm_setzero_si128())));
        if (same == 0xF) {
          x += 3;
          continue;
        }
        if (close.vector) {
          const int near = close4(a + 4 * x, vb, close.vthr);
          for (int i = 0; i < 4; ++i) {
            const int xi = x + i;
            if (same >> i & 1 || (m && m[xi] == 0)) continue;
            chg[xi] = 255;
            ++out.changed_count;
            if (near >> i & 1) continue;
            if (!found_near(sub, xi, y, radius, a + 4 * xi, close) ||
                !found_near(ref, xi, y, radius, b + 4 * xi, close)) {
              err[xi] = 255;
              ++out.errors;
            }
          }
          x += 3;
          continue;
        }
      }
#endif
      // Otherwise one word compare per pixel.
      if (((load(a + 4 * x) ^ load(b + 4 * x)) & lanes) == 0) continue;
      if (m && m[x] == 0) continue;
      chg[x] = 255;
      ++out.changed_count;
      if (close(a + 4 * x, b + 4 * x)) continue;
      if (!found_near(sub, x, y, radius, a + 4 * x, close) ||
          !found_near(ref, x, y, radius, b + 4 * x, close)) {
        err[x] = 255;
        ++out.errors;
      }
    }
  }
  return out;
}

}  // namespace glgrade::compare
