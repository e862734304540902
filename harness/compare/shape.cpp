#include "harness/compare/shape.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <unordered_map>
#include <vector>

namespace glgrade::compare {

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
  for (int y = 0; y < rgba.rows; ++y) {
    const uint8_t* p = rgba.ptr<uint8_t>(y);
    const uint8_t* m = care.empty() ? nullptr : care.ptr<uint8_t>(y);
    uint8_t* o = fg.ptr<uint8_t>(y);
    for (int x = 0; x < rgba.cols; ++x, p += 4) {
      const int d =
          std::max({std::abs(p[0] - bg[0]), std::abs(p[1] - bg[1]), std::abs(p[2] - bg[2])});
      o[x] = (d > threshold && (!m || m[x])) ? 255 : 0;
    }
  }
  return fg;
}

double iou(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat both, any;
  cv::bitwise_and(a, b, both);
  cv::bitwise_or(a, b, any);
  const int u = cv::countNonZero(any);
  return u == 0 ? 1.0 : double(cv::countNonZero(both)) / u;
}

cv::Mat unshift(const cv::Mat& image, int dx, int dy, const cv::Scalar& fill) {
  cv::Mat out(image.size(), image.type(), fill);
  const cv::Rect all(0, 0, image.cols, image.rows);
  const cv::Rect src = all & cv::Rect(dx, dy, image.cols, image.rows);
  if (src.area() > 0) image(src).copyTo(out(src - cv::Point(dx, dy)));
  return out;
}

namespace {

// Pixels where fg_ref(p) != fg_sub(p + d), counted over the union of both foregrounds.
int64_t disagreement(const cv::Mat& fg_ref, const cv::Mat& fg_sub, const cv::Rect& box_ref,
                     const cv::Rect& box_sub, cv::Point d) {
  const cv::Rect all(0, 0, fg_ref.cols, fg_ref.rows);
  const cv::Rect u = (box_ref | (box_sub - d)) & all;
  if (u.area() == 0) return 0;
  cv::Mat moved = cv::Mat::zeros(u.size(), CV_8U);
  const cv::Rect src = (u + d) & all;
  if (src.area() > 0) fg_sub(src).copyTo(moved(src - d - u.tl()));
  cv::Mat x;
  cv::bitwise_xor(fg_ref(u), moved, x);
  // Submitted foreground that the shift pushes out of the frame still disagrees.
  const int64_t lost = cv::countNonZero(fg_sub(box_sub)) - cv::countNonZero(moved);
  return cv::countNonZero(x) + lost;
}

}  // namespace

Offset estimate_offset(const cv::Mat& fg_ref, const cv::Mat& fg_sub, int max_offset) {
  Offset best;
  const cv::Rect box_ref = cv::boundingRect(fg_ref), box_sub = cv::boundingRect(fg_sub);
  best.disagreement_at_zero = disagreement(fg_ref, fg_sub, box_ref, box_sub, {0, 0});
  best.disagreement_at_offset = best.disagreement_at_zero;
  if (max_offset == 0 || box_ref.area() == 0 || box_sub.area() == 0 ||
      best.disagreement_at_zero == 0) {
    return best;
  }
  // Coarse guesses: phase correlation of downsampled masks, and the centroid displacement
  // (robust when the drawing is small against an empty frame).
  std::vector<cv::Point> guesses;
  const cv::Moments mr = cv::moments(fg_ref, true), ms = cv::moments(fg_sub, true);
  guesses.emplace_back(cvRound(ms.m10 / ms.m00 - mr.m10 / mr.m00),
                       cvRound(ms.m01 / ms.m00 - mr.m01 / mr.m00));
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
    return disagreement(fg_ref, fg_sub, box_ref, box_sub, d);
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
