// Frames on disk: PNG only, through libpng. This is the path the grader and the CLI use to read
// reference and submitted frames and to write evidence, many times per grade, so it must cost
// little to load and to run: libpng starts in microseconds, where Debian's OpenImageIO (and
// OpenCV's imgcodecs, which pulls in GDAL) bring 140-260 shared libraries and cost 0.2-1 s at
// every process start.
//
// Run-time libraries of the compare library (glgrade_compare): libopencv_core and
// libopencv_imgproc (with what Debian links them against: TBB, LAPACK/BLAS, libGLX), libpng16,
// zlib, libstdc++. Nothing else; bench/compare measures the process start.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

#include "harness/compare/image.h"

namespace glgrade::compare {

struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Largest image read (docs/compare.md, "Image files"): checked against the PNG header before
// any pixel memory is allocated. 16384 px a side, and 2^25 pixels (8K UHD, 7680 x 4320, fits):
// 128 MiB as RGBA8, and the comparison keeps a few frame-sized planes beside it.
inline constexpr int kMaxImageSide = 16384;
inline constexpr int64_t kMaxImagePixels = int64_t{1} << 25;

// Reads a PNG of any colour type and bit depth as RGBA8 (CV_8UC4, rows top-down): grey is
// replicated, palette and tRNS expanded, 16-bit rounded to 8, a missing alpha becomes 255.
// Throws ImageError naming the path: unreadable, not a PNG, over the size cap, corrupt.
cv::Mat load_rgba8(const std::string& path);

// Writes an 8-bit grey, RGB or RGBA image (channels in that order) as PNG, compressed for speed
// (zlib level 1, no row filter: evidence images are flat colour, where filters gain little).
// An RGBA image whose alpha is 255 everywhere is written as RGB. Throws ImageError on failure.
void save_png(const std::string& path, const cv::Mat& image);

}  // namespace glgrade::compare
