// LDR-FLIP (Andersson et al., "FLIP: A Difference Evaluator for Alternating Images", HPG 2020),
// implemented from the paper: CSF prefilter in YCxCz, Hunt-adjusted HyAB colour distance,
// edge/point feature differences on the achromatic channel. Error in [0, 1] per pixel.
#pragma once

#include <opencv2/core.hpp>

namespace glgrade::compare {

struct FlipResult {
  double mean = 0.0;
  // Percentiles of the error weighted by the error itself (as the FLIP tool reports them), so
  // the many error-free pixels of a frame do not pull them to zero.
  double weighted_q1 = 0.0, weighted_median = 0.0, weighted_q3 = 0.0;
  double max = 0.0;
  cv::Mat map;  // CV_32F, per-pixel error (only when requested)
};

// ref, sub: CV_8UC4 sRGB (alpha unused), equal size. ppd: observer pixels per degree.
// changed: optional CV_8U mask of non-identical pixels; untouched neighbourhoods are exactly 0.
FlipResult flip_ldr(const cv::Mat& ref, const cv::Mat& sub, double ppd, const cv::Mat& changed = {},
                    bool want_map = true);

}  // namespace glgrade::compare
