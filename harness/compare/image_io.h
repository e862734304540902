// Loading and saving frames through OpenImageIO (kept out of the pure core: Debian's
// OpenImageIO pulls in ~250 shared libraries and costs about a second at process start).
#pragma once

#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

#include "harness/compare/image.h"

namespace glgrade::compare {

struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads any image OpenImageIO understands and converts it with to_rgba8. Throws ImageError naming
// the path.
cv::Mat load_rgba8(const std::string& path);

// Writes an RGBA8 (or RGB8) image as PNG. Throws ImageError on failure.
void save_png(const std::string& path, const cv::Mat& image);

}  // namespace glgrade::compare
