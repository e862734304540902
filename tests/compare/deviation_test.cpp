#include "harness/compare/deviation.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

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

// The definition, pixel by pixel, against which the four-at-a-time paths are checked.
DeviationResult by_definition(const cv::Mat& ref, const cv::Mat& sub, std::array<int, 4> thr,
                              int radius, bool alpha, const cv::Mat& care) {
  const int channels = alpha ? 4 : 3;
  auto close = [&](cv::Vec4b p, cv::Vec4b q) {
    for (int c = 0; c < channels; ++c)
      if (std::abs(p[c] - q[c]) > thr[c]) return false;
    return true;
  };
  auto near = [&](const cv::Mat& img, int x, int y, cv::Vec4b p) {
    for (int yy = std::max(0, y - radius); yy <= std::min(img.rows - 1, y + radius); ++yy)
      for (int xx = std::max(0, x - radius); xx <= std::min(img.cols - 1, x + radius); ++xx)
        if (close(p, img.at<cv::Vec4b>(yy, xx))) return true;
    return false;
  };
  DeviationResult d;
  d.error = cv::Mat::zeros(ref.size(), CV_8U);
  d.changed = cv::Mat::zeros(ref.size(), CV_8U);
  for (int y = 0; y < ref.rows; ++y)
    for (int x = 0; x < ref.cols; ++x) {
      const cv::Vec4b p = ref.at<cv::Vec4b>(y, x), q = sub.at<cv::Vec4b>(y, x);
      bool same = true;
      for (int c = 0; c < channels; ++c) same &= p[c] == q[c];
      if (same || (!care.empty() && !care.at<uint8_t>(y, x))) continue;
      d.changed.at<uint8_t>(y, x) = 255;
      ++d.changed_count;
      if (!close(p, q) && (!near(sub, x, y, p) || !near(ref, x, y, q))) {
        d.error.at<uint8_t>(y, x) = 255;
        ++d.errors;
      }
    }
  return d;
}

TEST(Deviation, EqualsItsDefinitionOnNoiseForEveryRadiusThresholdAndWidth) {
  cv::RNG rng(3);
  int64_t errors = 0, forgiven = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int w = rng.uniform(1, 40), h = rng.uniform(1, 12);  // widths off the 4-pixel grid
    // Smooth enough that a nudged pixel often finds a close neighbour.
    cv::Mat coarse(h / 4 + 2, w / 4 + 2, CV_8UC4), ref;
    rng.fill(coarse, cv::RNG::UNIFORM, 0, 256);
    cv::resize(coarse, ref, {w, h}, 0, 0, cv::INTER_LINEAR);
    cv::Mat sub = ref.clone();
    for (int y = 0; y < h; ++y)  // a third unchanged, a third nudged, a third anything
      for (int x = 0; x < w; ++x) {
        cv::Vec4b& p = sub.at<cv::Vec4b>(y, x);
        const int kind = rng.uniform(0, 3);
        for (int c = 0; c < 4; ++c)
          p[c] = kind == 1   ? cv::saturate_cast<uint8_t>(p[c] + rng.uniform(-12, 13))
                 : kind == 2 ? uint8_t(rng.uniform(0, 256))
                             : p[c];
      }
    const std::array<int, 4> thr{rng.uniform(0, 30), rng.uniform(0, 30), rng.uniform(0, 30),
                                 trial % 5 == 0 ? 255 : rng.uniform(0, 30)};
    const int radius = rng.uniform(0, 4);
    const bool alpha = trial % 2;
    cv::Mat care;
    if (trial % 3 == 0) {
      care = cv::Mat(h, w, CV_8U);
      rng.fill(care, cv::RNG::UNIFORM, 0, 2);
    }
    const DeviationResult got = deviation_compare(ref, sub, thr, radius, alpha, care);
    const DeviationResult want = by_definition(ref, sub, thr, radius, alpha, care);
    ASSERT_EQ(got.errors, want.errors) << "trial " << trial;
    ASSERT_EQ(got.changed_count, want.changed_count) << "trial " << trial;
    EXPECT_EQ(cv::countNonZero(got.error != want.error), 0) << "trial " << trial;
    EXPECT_EQ(cv::countNonZero(got.changed != want.changed), 0) << "trial " << trial;
    errors += want.errors;
    forgiven += want.changed_count - want.errors;
  }
  EXPECT_GT(errors, 500) << forgiven;  // both outcomes, many times
  EXPECT_GT(forgiven, 500) << errors;
}

TEST(Deviation, TinyImagesDoNotReadOutOfBounds) {
  const cv::Mat ref = flat(1, 1, {0, 0, 0, 255}), sub = flat(1, 1, {50, 0, 0, 255});
  EXPECT_EQ(deviation_compare(ref, sub, kThr, 3, false, {}).errors, 1);
}

}  // namespace
}  // namespace glgrade::compare
