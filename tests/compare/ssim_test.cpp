#include "harness/compare/ssim.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/quality.hpp>

#include "harness/compare/deviation.h"
#include "synth.h"

namespace glgrade::compare {
namespace {

cv::Scalar opencv_ssim(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat ra, rb;
  cv::cvtColor(a, ra, cv::COLOR_RGBA2RGB);
  cv::cvtColor(b, rb, cv::COLOR_RGBA2RGB);
  return cv::quality::QualitySSIM::compute(ra, rb, cv::noArray());
}

void expect_agrees(const cv::Mat& a, const cv::Mat& b) {
  const cv::Scalar want = opencv_ssim(a, b);
  const SsimResult full = ssim_rgb(a, b);
  const cv::Mat changed = deviation_compare(a, b, {0, 0, 0, 0}, 0, false, {}).changed;
  const SsimResult tiled = ssim_rgb(a, b, changed);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(full.channel[c], want[c], 1e-3) << "channel " << c;
    EXPECT_NEAR(tiled.channel[c], want[c], 1e-3) << "channel " << c;
  }
}

TEST(Ssim, AgreesWithOpenCvQualityOnNoise) {
  cv::RNG rng(7);
  cv::Mat a(97, 131, CV_8UC4), b;
  rng.fill(a, cv::RNG::UNIFORM, 0, 256);
  cv::Mat noise(a.size(), CV_8UC4);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 40);
  cv::add(a, noise, b);
  expect_agrees(a, b);
}

TEST(Ssim, AgreesWithOpenCvQualityOnLocalChangeAcrossTiles) {
  // The change straddles tile borders and touches the image edge: the tiled path must see the
  // same neighbourhoods (and reflect-101 borders) as a whole-image filter.
  const cv::Mat a = synth::frame();
  cv::Mat b = a.clone();
  b(cv::Rect(60, 0, 10, 70)).setTo(cv::Scalar(255, 0, 0, 255));
  b(cv::Rect(190, 140, 10, 10)).setTo(cv::Scalar(0, 0, 255, 255));
  expect_agrees(a, b);
}

TEST(Ssim, AgreesOnImagesSmallerThanTheWindow) {
  cv::Mat a(5, 3, CV_8UC4, cv::Scalar(10, 20, 30, 255)), b = a.clone();
  b.at<cv::Vec4b>(2, 1) = {200, 20, 30, 255};
  expect_agrees(a, b);
}

TEST(Ssim, IdenticalImagesScoreExactlyOne) {
  const cv::Mat a = synth::frame();
  const cv::Mat none = cv::Mat::zeros(a.size(), CV_8U);
  EXPECT_EQ(ssim_rgb(a, a, none).mean, 1.0);
}

TEST(Ssim, TiledMapEqualsWholeFrameAtSpanAndFrameEdges) {
  // As for FLIP: each span blurs only its own pixels, with the reflect-101 border only at the
  // frame's edges.
  const cv::Mat a = synth::frame();
  cv::Mat b = a.clone();
  const cv::Scalar white(255, 255, 255, 255);
  b(cv::Rect(0, 0, 3, 3)).setTo(white);
  b(cv::Rect(a.cols - 2, 70, 2, 9)).setTo(white);
  b(cv::Rect(40, a.rows - 1, 7, 1)).setTo(white);
  b.at<cv::Vec4b>(63, 95) = {0, 0, 0, 255};
  b.at<cv::Vec4b>(64, 96) = {255, 0, 255, 255};
  const cv::Mat changed = deviation_compare(a, b, {0, 0, 0, 0}, 0, false, {}).changed;
  const SsimResult full = ssim_rgb(a, b, {}, true), tiled = ssim_rgb(a, b, changed, true);
  EXPECT_LT(full.mean, 1.0);
  EXPECT_NEAR(cv::norm(full.map, tiled.map, cv::NORM_INF), 0.0, 1e-6);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(full.channel[c], tiled.channel[c], 1e-9);
}

TEST(Ssim, MapMarksWhereStructureDiffers) {
  const cv::Mat a = synth::frame();
  cv::Mat b = a.clone();
  b(cv::Rect(150, 20, 20, 20)).setTo(cv::Scalar(255, 255, 255, 255));
  const SsimResult r = ssim_rgb(a, b, {}, true);
  EXPECT_LT(r.map.at<float>(30, 160), 0.5f);
  EXPECT_FLOAT_EQ(r.map.at<float>(140, 10), 1.0f);
}

}  // namespace
}  // namespace glgrade::compare
