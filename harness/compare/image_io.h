// Loading and saving frames. In memory a frame is a cv::Mat of type CV_8UC4, channels in
// R,G,B,A order, rows top-down: the layout glgrade's renderer writes to PNG.
#pragma once

#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

namespace glgrade::compare {

struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads any image OpenImageIO understands and converts it to RGBA8 (grey is replicated, a
// missing alpha becomes 255, wider types are rescaled). Throws ImageError naming the path.
cv::Mat load_rgba8(const std::string& path);

// Converts an in-memory image of 1..4 channels and depth 8U/16U/32F to RGBA8, same rules as
// load_rgba8. An empty input gives an empty output.
cv::Mat to_rgba8(const cv::Mat& image);

// Writes an RGBA8 (or RGB8) image as PNG. Throws ImageError on failure.
void save_png(const std::string& path, const cv::Mat& image);

}  // namespace glgrade::compare
