// filter_pass must give cv::filter2D's bits, or SSIM and FLIP would depend on the CPU.
#include "harness/compare/filter.h"

#include <gtest/gtest.h>

#include <cstring>
#include <opencv2/imgproc.hpp>

namespace glgrade::compare {
namespace {

struct Case {
  int channels, taps, border;
  bool horizontal, zero_centre;
};

TEST(FilterPass, GivesCvFilter2DsBitsForEveryShapeRoiAndBorder) {
  if (!filter_has_avx512()) GTEST_SKIP() << "filter_pass is cv::filter2D itself on this CPU";
  cv::RNG rng(11);
  int cases = 0;
  for (int channels : {1, 3})
    for (int taps : {9, 11, 19, 21})
      for (int border : {cv::BORDER_REPLICATE, cv::BORDER_REFLECT_101})
        for (bool horizontal : {true, false})
          for (int trial = 0; trial < 24; ++trial) {
            // Sizes from below the kernel to a few vectors plus a tail; ROIs touching edges.
            const int w = rng.uniform(1, 180), h = rng.uniform(1, 60);
            cv::Mat whole(h + 6, w + 6, CV_32FC(channels));
            rng.fill(whole, cv::RNG::UNIFORM, -50.0, 150.0);
            // Every third image is a view, whose neighbours OpenCV reads from its parent.
            const cv::Mat image = trial % 3 == 2 ? whole(cv::Rect(3, 3, w, h)) : whole;
            cv::Mat k = cv::getGaussianKernel(taps, taps / 6.0, CV_32F);
            if (trial % 2) {  // an edge detector: signed, with a zero centre tap
              for (int i = 0; i < taps; ++i) k.at<float>(i) *= float(i - taps / 2);
            }
            if (horizontal) k = k.t();
            const int x = rng.uniform(0, image.cols), y = rng.uniform(0, image.rows);
            const cv::Rect roi(x, y, rng.uniform(1, image.cols - x + 1),
                               rng.uniform(1, image.rows - y + 1));
            cv::Mat expected;
            cv::filter2D(image(roi), expected, CV_32F, k, cv::Point(-1, -1), 0, border);
            const cv::Mat got = filter_pass(image, roi, k, border);
            ASSERT_EQ(got.size(), expected.size());
            ASSERT_EQ(got.type(), expected.type());
            ASSERT_EQ(std::memcmp(got.data, expected.data, expected.total() * expected.elemSize()),
                      0)
                << channels << " channels, " << taps << " taps, border " << border
                << (horizontal ? " horizontal" : " vertical") << ", image " << image.cols << "x"
                << image.rows << ", roi " << roi;
            ++cases;
          }
  EXPECT_EQ(cases, 768);
}

// FLIP reads Y once for its CSF and three detectors, which differ in size and zero taps.
TEST(FilterPass, KernelsSharingAnInputEachGiveCvFilter2DsBits) {
  if (!filter_has_avx512()) GTEST_SKIP() << "filter_passes is cv::filter2D itself on this CPU";
  cv::RNG rng(12);
  for (bool horizontal : {true, false}) {
    for (int count = 1; count <= 4; ++count) {
      cv::Mat image(57, 149, CV_32F);
      rng.fill(image, cv::RNG::UNIFORM, -16.0, 100.0);
      std::vector<cv::Mat> kernels;
      for (int j = 0; j < count; ++j) {
        const int taps = 2 * rng.uniform(1, 11) + 1;
        cv::Mat k = cv::getGaussianKernel(taps, taps / 6.0, CV_32F);
        if (j % 2) {
          for (int i = 0; i < taps; ++i) k.at<float>(i) *= float(i - taps / 2);
        }
        kernels.push_back(horizontal ? cv::Mat(k.t()) : k);
      }
      for (const cv::Rect roi : {cv::Rect(0, 0, 149, 57), cv::Rect(5, 3, 131, 40)}) {
        const std::vector<cv::Mat> got = filter_passes(image, roi, kernels, cv::BORDER_REPLICATE);
        ASSERT_EQ(got.size(), kernels.size());
        for (int j = 0; j < count; ++j) {
          cv::Mat expected;
          cv::filter2D(image(roi), expected, CV_32F, kernels[j], cv::Point(-1, -1), 0,
                       cv::BORDER_REPLICATE);
          EXPECT_EQ(std::memcmp(got[j].data, expected.data, expected.total() * 4), 0)
              << "kernel " << j << " of " << count << (horizontal ? " horizontal" : " vertical");
        }
      }
    }
  }
}

}  // namespace
}  // namespace glgrade::compare
