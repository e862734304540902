#include "harness/compare/shape.h"

#include <gtest/gtest.h>

#include "synth.h"

namespace glgrade::compare {
namespace {

cv::Mat fg(const cv::Mat& img) {
  return foreground_mask(img, {0, 0, 0}, 24, {});
}

TEST(Background, IsTheMostFrequentBorderColour) {
  cv::Mat img(20, 20, CV_8UC4, cv::Scalar(10, 20, 30, 255));
  img(cv::Rect(0, 0, 20, 3)).setTo(cv::Scalar(200, 0, 0, 255));  // 20 of 76 border pixels
  EXPECT_EQ(detect_background(img), (std::array<int, 3>{10, 20, 30}));
  EXPECT_EQ(detect_background(cv::Mat()), (std::array<int, 3>{0, 0, 0}));
}

TEST(Foreground, ThresholdIsExclusive) {
  cv::Mat img(1, 2, CV_8UC4, cv::Scalar(0, 0, 0, 255));
  img.at<cv::Vec4b>(0, 0) = {24, 0, 0, 255};
  img.at<cv::Vec4b>(0, 1) = {25, 0, 0, 255};
  const cv::Mat m = fg(img);
  EXPECT_EQ(m.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(m.at<uint8_t>(0, 1), 255);
}

TEST(Offset, WholeDrawingSevenPixelsRight) {
  const cv::Mat ref = synth::frame(), sub = synth::frame({}, {107, 75});
  const Offset o = estimate_offset(fg(ref), fg(sub), 32);
  EXPECT_EQ(o.dx, 7);
  EXPECT_EQ(o.dy, 0);
  EXPECT_LT(o.disagreement_at_offset, o.disagreement_at_zero / 10);
}

TEST(Offset, LeftAndUpAreNegative) {
  const Offset o = estimate_offset(fg(synth::frame()), fg(synth::frame({}, {88, 70})), 32);
  EXPECT_EQ(o.dx, -12);
  EXPECT_EQ(o.dy, -5);
}

TEST(Offset, ShiftBeyondTheSearchRangeIsNotReported) {
  const cv::Mat ref = fg(synth::frame()), sub = fg(synth::frame({}, {107, 75}));
  EXPECT_EQ(estimate_offset(ref, sub, 7).dx, 7);
  EXPECT_EQ(estimate_offset(ref, sub, 6).dx, 0);
}

TEST(Offset, ADifferentDrawingIsNotCalledAShift) {
  synth::Shapes other;
  other.with_ball = false;
  const Offset o = estimate_offset(fg(synth::frame()), fg(synth::frame(other)), 32);
  EXPECT_EQ(o.dx, 0);
  EXPECT_EQ(o.dy, 0);
}

TEST(Offset, EmptyForegroundsGiveNoShift) {
  const cv::Mat empty = cv::Mat::zeros(10, 10, CV_8U);
  EXPECT_EQ(estimate_offset(empty, empty, 5).dx, 0);
}

TEST(Unshift, MovesContentBackAndFillsTheGap) {
  cv::Mat img(3, 4, CV_8U, cv::Scalar(0));
  img.at<uint8_t>(1, 3) = 9;
  const cv::Mat back = unshift(img, 2, 1, cv::Scalar(5));
  EXPECT_EQ(back.at<uint8_t>(0, 1), 9);
  EXPECT_EQ(back.at<uint8_t>(2, 3), 5);
}

TEST(ShapeAnalysis, MirrorAndScaleAreSeenThroughTheBoundingBox) {
  const cv::Mat ref = fg(synth::frame());
  const ShapeAnalysis mirrored = analyse_shape(ref, fg(synth::frame({}, {100, 75, -1, 1})));
  EXPECT_GT(mirrored.iou_mirror_h, 0.9);
  EXPECT_LT(mirrored.iou_normalized, 0.8);
  const ShapeAnalysis scaled = analyse_shape(ref, fg(synth::frame({}, {100, 75, 1.25, 1.25})));
  EXPECT_NEAR(scaled.scale_x, 1.25, 0.03);
  EXPECT_NEAR(scaled.scale_y, 1.25, 0.03);
  EXPECT_GT(scaled.iou_normalized, 0.9);
}

}  // namespace
}  // namespace glgrade::compare
