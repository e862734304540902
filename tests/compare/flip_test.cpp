#include "harness/compare/flip.h"

#include <gtest/gtest.h>

#include "harness/compare/deviation.h"
#include "synth.h"

namespace glgrade::compare {
namespace {

cv::Mat flat(int w, int h, cv::Scalar rgb) {
  return cv::Mat(h, w, CV_8UC4, rgb + cv::Scalar(0, 0, 0, 255));
}

TEST(Flip, IdenticalImagesHaveZeroError) {
  const cv::Mat a = synth::frame();
  const FlipResult r = flip_ldr(a, a, 67);
  EXPECT_EQ(r.mean, 0.0);
  EXPECT_EQ(r.max, 0.0);
}

TEST(Flip, GreenAgainstBlueIsTheMaximalErrorOfOne) {
  // The paper normalises colour error by the Hunt-HyAB distance of green and blue, and flat
  // fields have no features, so the error there is exactly 1.
  const FlipResult r = flip_ldr(flat(48, 48, {0, 255, 0}), flat(48, 48, {0, 0, 255}), 67);
  EXPECT_NEAR(r.map.at<float>(24, 24), 1.0f, 1e-4f);
  EXPECT_NEAR(r.mean, 1.0, 1e-4);
}

TEST(Flip, LargerColourDifferenceGivesLargerError) {
  const cv::Mat ref = flat(32, 32, {120, 120, 120});
  const double small = flip_ldr(ref, flat(32, 32, {120, 130, 120}), 67).mean;
  const double large = flip_ldr(ref, flat(32, 32, {120, 180, 120}), 67).mean;
  EXPECT_GT(small, 0.0);
  EXPECT_GT(large, small);
  EXPECT_LE(large, 1.0);
}

TEST(Flip, FineDetailMattersLessForADistantObserver) {
  // A one-pixel checkerboard averages to grey for the CSF when pixels are small (high ppd).
  cv::Mat checker(32, 32, CV_8UC4);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const uint8_t v = (x + y) % 2 ? 255 : 0;
      checker.at<cv::Vec4b>(y, x) = {v, v, v, 255};
    }
  const cv::Mat grey = flat(32, 32, {188, 188, 188});  // sRGB of linear 0.5
  EXPECT_LT(flip_ldr(checker, grey, 200).map.at<float>(16, 16),
            flip_ldr(checker, grey, 10).map.at<float>(16, 16));
}

TEST(Flip, TiledPathEqualsWholeImage) {
  const cv::Mat a = synth::frame();
  cv::Mat b = a.clone();
  b(cv::Rect(62, 60, 5, 40)).setTo(cv::Scalar(255, 255, 255, 255));
  const cv::Mat changed = deviation_compare(a, b, {0, 0, 0, 0}, 0, false, {}).changed;
  const FlipResult full = flip_ldr(a, b, 67), tiled = flip_ldr(a, b, 67, changed);
  EXPECT_GT(full.mean, 0.0);
  EXPECT_NEAR(cv::norm(full.map, tiled.map, cv::NORM_INF), 0.0, 1e-6);
}

TEST(Flip, TiledPathEqualsWholeImageAtSpanAndFrameEdges) {
  // Changes touching the frame's corner and edges, and single pixels just either side of a
  // 32x64 tile corner: each span filters only its own pixels, reading neighbours (and the
  // replicate border) as the whole frame would.
  const cv::Mat a = synth::frame();
  cv::Mat b = a.clone();
  const cv::Scalar white(255, 255, 255, 255);
  b(cv::Rect(0, 0, 3, 3)).setTo(white);
  b(cv::Rect(a.cols - 2, 70, 2, 9)).setTo(white);
  b(cv::Rect(40, a.rows - 1, 7, 1)).setTo(white);
  b.at<cv::Vec4b>(63, 95) = {0, 0, 0, 255};
  b.at<cv::Vec4b>(64, 96) = {255, 0, 255, 255};
  const cv::Mat changed = deviation_compare(a, b, {0, 0, 0, 0}, 0, false, {}).changed;
  const FlipResult full = flip_ldr(a, b, 67), tiled = flip_ldr(a, b, 67, changed);
  EXPECT_GT(full.mean, 0.0);
  EXPECT_NEAR(cv::norm(full.map, tiled.map, cv::NORM_INF), 0.0, 1e-6);
  EXPECT_NEAR(full.mean, tiled.mean, 1e-9);
}

TEST(Flip, WeightedPercentilesAreOrderedAndBounded) {
  const cv::Mat a = synth::frame();
  cv::Mat b = a.clone();
  b(cv::Rect(10, 10, 30, 30)).setTo(cv::Scalar(255, 255, 255, 255));
  b(cv::Rect(150, 100, 30, 30)).setTo(cv::Scalar(30, 30, 30, 255));
  const FlipResult r = flip_ldr(a, b, 67);
  EXPECT_GT(r.weighted_q1, 0.0);
  EXPECT_LE(r.weighted_q1, r.weighted_median);
  EXPECT_LE(r.weighted_median, r.weighted_q3);
  EXPECT_LE(r.weighted_q3, r.max);
  EXPECT_LE(r.max, 1.0);
  // Most of the frame is unchanged, so the mean sits far below the weighted median.
  EXPECT_LT(r.mean, r.weighted_median);
}

TEST(Flip, TinyImagesAreHandled) {
  const FlipResult r = flip_ldr(flat(1, 1, {0, 0, 0}), flat(1, 1, {255, 255, 255}), 67);
  EXPECT_GT(r.mean, 0.5);
  EXPECT_LE(r.mean, 1.0);
}

}  // namespace
}  // namespace glgrade::compare
