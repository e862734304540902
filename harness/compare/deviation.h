// Shift-tolerant, bidirectional, per-channel comparison after dEQP's
// intThresholdPositionDeviationCompare: a pixel passes when the other image has a pixel
// within +-radius whose every channel is within the threshold, checked reference->submitted
// and submitted->reference.
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>

namespace glgrade::compare {

struct DeviationResult {
  cv::Mat error;       // CV_8U, 255 where the pixel fails either direction
  cv::Mat changed;     // CV_8U, 255 where the two pixels are not bit-identical
  int64_t errors = 0;  // non-zero pixels of `error`
  int64_t changed_count = 0;
};

// ref and sub: CV_8UC4 of equal size. care: empty or CV_8U of the same size, zero = skip
// (a skipped pixel never fails and never counts as changed).
DeviationResult deviation_compare(const cv::Mat& ref, const cv::Mat& sub,
                                  const std::array<int, 4>& threshold, int radius,
                                  bool compare_alpha, const cv::Mat& care);

}  // namespace glgrade::compare
