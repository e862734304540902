// The comparison: a pure function from (reference, submitted, settings) to figures, a status,
// findings that say what kind of difference it is, and evidence images. Frames are read and
// evidence written by image_io.h / evidence_io.h. At run time the compare library needs
// libopencv_core, libopencv_imgproc, libpng16 and zlib (and what Debian links those against);
// no image codec library (see image_io.h).
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harness/compare/settings.h"
#include "harness/compare/shape.h"

namespace glgrade::compare {

enum class Status { kIdentical, kSizeMismatch, kMatch, kMismatch };
const char* to_string(Status s);  // "identical", "size_mismatch", "match", "mismatch"

enum class FindingKind {
  kShifted,        // whole drawing displaced by (dx, dy)
  kMirrored,       // axis: 'h' (left-right) or 'v' (top-bottom)
  kScaled,         // scale_x, scale_y
  kMissingObject,  // reference foreground not drawn
  kExtraObject,    // foreground drawn where the reference has background
  kWrongColour,    // colours differ strongly (delta_e >= wrong_colour_delta_e)
  kShading,        // colours differ slightly (lighting, shading)
  kDifferent,      // differences that fit none of the above
};
const char* to_string(FindingKind k);

struct Finding {
  FindingKind kind;
  int64_t pixels = 0;
  int dx = 0, dy = 0;
  char axis = 0;
  double scale_x = 1, scale_y = 1;
  double delta_e = 0;
};

struct Result {
  Status status = Status::kIdentical;
  cv::Size ref_size, sub_size;
  int64_t compared_pixels = 0;  // minus ignored pixels
  int64_t changed_pixels = 0;   // not bit-identical
  int64_t mismatch_pixels = 0;  // failing the shift-tolerant test
  double mismatch_ratio = 0;    // mismatch_pixels / compared_pixels
  // Mismatched pixels by role: reference drawn but not submitted, the reverse, both drawn.
  int64_t missing_pixels = 0, extra_pixels = 0, colour_pixels = 0;
  std::array<int, 2> offset{0, 0};  // [dx, dy], x right, y down
  bool offset_forgiven = false;     // within offset_tolerance: figures are of the aligned pair
  int64_t aligned_mismatch_pixels = 0;
  double aligned_mismatch_ratio = 0;
  double ssim = 1;
  std::array<double, 3> ssim_channels{1, 1, 1};
  double flip_mean = 0, flip_q1 = 0, flip_median = 0, flip_q3 = 0, flip_max = 0;
  std::array<int, 3> background{0, 0, 0};
  int64_t foreground_ref = 0, foreground_sub = 0;
  double iou = 1, aligned_iou = 1;
  int64_t common_foreground = 0;  // pixels where CIEDE2000 is measured
  double delta_e_mean = 0, delta_e_max = 0, delta_e_mismatch_mean = 0;
  ShapeAnalysis shape;
  std::vector<std::string> failed_gates;  // "mismatch_ratio", "ssim", "flip_mean", "iou"
  std::vector<Finding> findings;
};

struct Evidence {
  cv::Mat error_mask;    // CV_8U, 255 = mismatched pixel
  cv::Mat diff;          // RGBA8: dimmed reference, red = colour, blue = missing, green = extra
  cv::Mat flip_heatmap;  // RGBA8, magma colour map of the FLIP error
  cv::Mat side_by_side;  // RGBA8: reference | submitted | diff
};

struct Comparison {
  Result result;
  Evidence evidence;  // empty images when settings.evidence is false
};

// Which of the evidence images a caller shows (with settings.evidence; the error mask always):
// the others are not rendered. A caller may do without the heatmap, or, for a pair that does not
// differ in one pixel (Status::kIdentical), without any picture beyond the two frames.
struct EvidenceKinds {
  bool heatmap = true;
  bool of_identical = true;  // diff, heatmap and side-by-side of an identical pair
};

// ref, sub: any 1..4 channel 8U/16U/32F image (converted to RGBA8). care: optional mask of the
// reference's size; black or fully transparent pixels are ignored (as are settings.ignore).
// Throws SettingsError if the care mask's size does not fit.
Comparison compare_images(const cv::Mat& ref, const cv::Mat& sub, const Settings& settings,
                          const cv::Mat& care = {}, const EvidenceKinds& kinds = {});

}  // namespace glgrade::compare
