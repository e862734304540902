// The one-dimensional filter passes SSIM and FLIP are built from. Each output is what
// cv::filter2D gives on a CPU with FMA (OpenCV's AVX2 loops): the fused multiply-add chain over
// the kernel's non-zero taps in order, starting from 0. Where the CPU has AVX-512 the chain runs
// in filter_avx512.cpp, 16 lanes at a time and for up to four kernels per read of the input
// (OpenCV's Debian build dispatches its filters up to AVX2 only, one kernel per call);
// elsewhere cv::filter2D runs itself. The bits are the same either way
// (tests/compare/filter_test.cpp).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace glgrade::compare {

// cv::filter2D(image(roi), out, CV_32F, kernel, centre anchor, delta 0, border): the pixels
// around roi come from image (and from the matrix image is a view of, as OpenCV reads them),
// and `border` (cv::BORDER_REPLICATE or cv::BORDER_REFLECT_101) applies beyond its edges.
// image: CV_32F, any channel count; kernel: CV_32F, 1 x n (horizontal) or n x 1 (vertical),
// n odd.
cv::Mat filter_pass(const cv::Mat& image, const cv::Rect& roi, const cv::Mat& kernel, int border);

// filter_pass of each kernel (1 to 4, all horizontal or all vertical, sizes may differ) over the
// same input, which is read once for all of them.
std::vector<cv::Mat> filter_passes(const cv::Mat& image, const cv::Rect& roi,
                                   const std::vector<cv::Mat>& kernels, int border);

// True when filter_pass runs its AVX-512 loop rather than cv::filter2D.
bool filter_has_avx512();

// filter_pass's AVX-512 loop (filter_avx512.cpp); call it only when filter_has_avx512().
// For i in [0, n) and each kernel j < count: out[j][i] is the chain, over the offsets t in
// order that kernel j uses (bit j of use[t]), of src[t][i] * w[t * count + j].
void filter_chain_avx512(const float* const* src, const float* w, const uint8_t* use, int offsets,
                         int count, int n, float* const* out);

}  // namespace glgrade::compare
