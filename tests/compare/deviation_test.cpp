#include "harness/compare/deviation.h"

#include <gtest/gtest.h>

namespace glgrade::compare {
namespace {

const std::array<int, 4> kThr{12, 12, 12, 12};

cv::Mat flat(int w, int h, cv::Vec4b c) {
  return cv::Mat(h, w, CV_8UC4, cv::Scalar(c[0], c[1], c[2], c[3]));
}

TEST(Deviation, ChannelDifferenceAtThresholdPassesOneAboveFails) {
  const cv::Mat ref = flat(8, 8, {100, 100, 100, 255});
  EXPECT_EQ(deviation_compare(ref, flat(8, 8, {100, 112, 100, 255}), kThr, 1, false, {}).errors, 0);
  EXPECT_EQ(deviation_compare(ref, flat(8, 8, {100, 113, 100, 255}), kThr, 1, false, {}).errors,
            64);
}

TEST(Deviation, ShiftWithinRadiusPassesBeyondFails) {
  cv::Mat ref = flat(20, 20, {0, 0, 0, 255}), sub = ref.clone(), far = ref.clone();
  ref(cv::Rect(5, 5, 6, 6)).setTo(cv::Scalar(255, 255, 255, 255));
  sub(cv::Rect(7, 5, 6, 6)).setTo(cv::Scalar(255, 255, 255, 255));
  far(cv::Rect(8, 5, 6, 6)).setTo(cv::Scalar(255, 255, 255, 255));
  EXPECT_EQ(deviation_compare(ref, sub, kThr, 2, false, {}).errors, 0);
  EXPECT_GT(deviation_compare(ref, far, kThr, 2, false, {}).errors, 0);
}

TEST(Deviation, ThinExtraLineFailsInTheSubmittedToReferenceDirection) {
  // Every reference pixel finds a black neighbour in the submission, so a one-way test passes;
  // the white line itself has no match in the reference.
  const cv::Mat ref = flat(10, 10, {0, 0, 0, 255});
  cv::Mat sub = ref.clone();
  sub.col(4).setTo(cv::Scalar(255, 255, 255, 255));
  const DeviationResult d = deviation_compare(ref, sub, kThr, 1, false, {});
  EXPECT_EQ(d.errors, 10);
  EXPECT_EQ(d.changed_count, 10);
}

TEST(Deviation, AlphaIgnoredUnlessRequested) {
  const cv::Mat ref = flat(4, 4, {10, 10, 10, 255}), sub = flat(4, 4, {10, 10, 10, 0});
  EXPECT_EQ(deviation_compare(ref, sub, kThr, 1, false, {}).changed_count, 0);
  EXPECT_EQ(deviation_compare(ref, sub, kThr, 1, true, {}).errors, 16);
}

TEST(Deviation, CareMaskSkipsPixels) {
  const cv::Mat ref = flat(4, 4, {0, 0, 0, 255}), sub = flat(4, 4, {200, 0, 0, 255});
  cv::Mat care(4, 4, CV_8U, cv::Scalar(255));
  care.row(0).setTo(0);
  EXPECT_EQ(deviation_compare(ref, sub, kThr, 1, false, care).errors, 12);
}

TEST(Deviation, TinyImagesDoNotReadOutOfBounds) {
  const cv::Mat ref = flat(1, 1, {0, 0, 0, 255}), sub = flat(1, 1, {50, 0, 0, 255});
  EXPECT_EQ(deviation_compare(ref, sub, kThr, 3, false, {}).errors, 1);
}

}  // namespace
}  // namespace glgrade::compare
