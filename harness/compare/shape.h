// Foreground (pixels unlike the background colour) and what its geometry says: overlap, a
// whole-drawing shift, and bounding-box-normalised comparisons that reveal mirroring/scaling.
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>

namespace glgrade::compare {

// Most frequent RGB colour on the image border (glClear colour in practice). {0,0,0} if empty.
std::array<int, 3> detect_background(const cv::Mat& rgba);

// CV_8U, 255 where some RGB channel differs from bg by more than threshold and care != 0.
cv::Mat foreground_mask(const cv::Mat& rgba, const std::array<int, 3>& bg, int threshold,
                        const cv::Mat& care);

double iou(const cv::Mat& a, const cv::Mat& b);  // of two CV_8U masks; 1 when both are empty

struct Offset {
  int dx = 0, dy = 0;                  // submitted content sits at reference position + (dx, dy)
  int64_t disagreement_at_zero = 0;    // foreground XOR without shifting
  int64_t disagreement_at_offset = 0;  // foreground XOR after shifting by (dx, dy)
};

// Translation of fg_sub against fg_ref within +-max_offset that best explains the difference.
// (0, 0) unless the shift removes at least a tenth of the foreground disagreement.
Offset estimate_offset(const cv::Mat& fg_ref, const cv::Mat& fg_sub, int max_offset);

// Moves content by (-dx, -dy), so that a submitted frame shifted by (dx, dy) lines up with the
// reference. Uncovered pixels take `fill`.
cv::Mat unshift(const cv::Mat& image, int dx, int dy, const cv::Scalar& fill);

struct ShapeAnalysis {
  cv::Rect bbox_ref, bbox_sub;
  double scale_x = 1.0, scale_y = 1.0;  // submitted bbox size / reference bbox size
  double iou_normalized = 0.0;          // after mapping the submitted bbox onto the reference's
  double iou_mirror_h = 0.0;            // same, mirrored left-right
  double iou_mirror_v = 0.0;            // same, mirrored top-bottom
};

ShapeAnalysis analyse_shape(const cv::Mat& fg_ref, const cv::Mat& fg_sub);

}  // namespace glgrade::compare
