// Evidence images: what a student looks at instead of reading figures.
#pragma once

#include <opencv2/core.hpp>

namespace glgrade::compare {

// Dimmed grey reference; mismatched pixels in red (colour differs), blue (reference drawn,
// submission not: missing) or green (submission drew over background: extra).
cv::Mat render_diff(const cv::Mat& ref, const cv::Mat& error, const cv::Mat& fg_ref,
                    const cv::Mat& fg_sub);
// FLIP error in [0, 1] through the magma colour map (black = no visible difference).
cv::Mat render_heatmap(const cv::Mat& flip_map);
// reference | submitted | diff under bilingual captions; diff may be empty (size mismatch).
cv::Mat render_side_by_side(const cv::Mat& ref, const cv::Mat& sub, const cv::Mat& diff);

}  // namespace glgrade::compare
