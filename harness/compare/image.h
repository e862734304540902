// In memory a frame is a cv::Mat of type CV_8UC4, channels in R,G,B,A order, rows top-down:
// the layout glgrade's renderer writes to PNG.
#pragma once

#include <opencv2/core.hpp>

namespace glgrade::compare {

// Converts an image of 1..4 channels and depth 8U/16U/32F to RGBA8 (grey is replicated, a
// missing alpha becomes 255, wider types are rescaled). An empty input gives an empty output.
cv::Mat to_rgba8(const cv::Mat& image);

}  // namespace glgrade::compare
