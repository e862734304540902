#include "harness/compare/flip.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "harness/compare/deviation.h"
#include "harness/compare/flip_pixel.h"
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

// flip.cpp picks the per-pixel loop's build by the CPU; every build must give the same bits, or
// a grade would depend on the machine. The baseline is this file's own copy of the loop.
TEST(Flip, PerPixelBuildsForEachCpuAgreeBitForBit) {
  __builtin_cpu_init();
  const bool avx2 = __builtin_cpu_supports("avx2"), avx512 = __builtin_cpu_supports("avx512f");
  if (!avx2 && !avx512) GTEST_SKIP() << "this CPU runs the baseline build only";
  constexpr int n = 203;  // whole vectors and a tail in every build
  cv::RNG rng(7);
  std::vector<std::vector<float>> in(14, std::vector<float>(n));
  for (int k = 0; k < 14; ++k) {
    // Filtered Y, Cx, Cz of both images, then the detectors' small responses.
    const float lo = k < 6 ? (k % 3 == 0 ? -16.0f : -120.0f) : -0.08f;
    const float hi = k < 6 ? (k % 3 == 0 ? 100.0f : 120.0f) : 0.08f;
    for (float& v : in[k]) v = rng.uniform(lo, hi);
  }
  float gl, ga, gb, bl, ba, bb;
  linear_to_hunt(0, 1, 0, gl, ga, gb);
  linear_to_hunt(0, 0, 1, bl, ba, bb);
  const float cmax = std::pow(hyab(gl, ga, gb, bl, ba, bb), kQc);
  auto run = [&](auto row) {
    std::vector<float> e(n);
    row(in[0].data(), in[1].data(), in[2].data(), in[3].data(), in[4].data(), in[5].data(),
        in[6].data(), in[7].data(), in[8].data(), in[9].data(), in[10].data(), in[11].data(),
        in[12].data(), in[13].data(), n, cmax, e.data());
    return e;
  };
  const std::vector<float> base = run(flip_row_body);
  EXPECT_GT(*std::max_element(base.begin(), base.end()), 0.1f);
  if (avx2) EXPECT_EQ(std::memcmp(run(flip_row_avx2).data(), base.data(), n * 4), 0) << "AVX2";
  if (avx512)
    EXPECT_EQ(std::memcmp(run(flip_row_avx512).data(), base.data(), n * 4), 0) << "AVX-512";
}

TEST(Flip, TinyImagesAreHandled) {
  const FlipResult r = flip_ldr(flat(1, 1, {0, 0, 0}), flat(1, 1, {255, 255, 255}), 67);
  EXPECT_GT(r.mean, 0.5);
  EXPECT_LE(r.mean, 1.0);
}

}  // namespace
}  // namespace glgrade::compare
