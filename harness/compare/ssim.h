// SSIM (Wang et al. 2004) with the conventions of cv::quality::QualitySSIM: 11x11 Gaussian
// window, sigma 1.5, reflect-101 borders, C1 = (0.01*255)^2, C2 = (0.03*255)^2, per channel.
#pragma once

#include <array>
#include <opencv2/core.hpp>

namespace glgrade::compare {

struct SsimResult {
  double mean = 1.0;  // average of the R, G, B channel means
  std::array<double, 3> channel{1, 1, 1};
  cv::Mat map;  // CV_32F min over channels, only when requested
};

// ref, sub: CV_8UC4 (alpha unused) of equal size. changed: optional CV_8U mask of pixels
// that are not bit-identical; when given, unchanged neighbourhoods are skipped (exactly 1).
SsimResult ssim_rgb(const cv::Mat& ref, const cv::Mat& sub, const cv::Mat& changed = {},
                    bool want_map = false);

}  // namespace glgrade::compare
