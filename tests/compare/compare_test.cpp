#include "harness/compare/compare.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "synth.h"

namespace glgrade::compare {
namespace {

using synth::Shapes;
using synth::View;

Result run(const cv::Mat& ref, const cv::Mat& sub, Settings s = {}) {
  s.evidence = false;
  return compare_images(ref, sub, s).result;
}

bool has(const Result& r, FindingKind k) {
  for (const Finding& f : r.findings)
    if (f.kind == k) return true;
  return false;
}

const Finding& get(const Result& r, FindingKind k) {
  for (const Finding& f : r.findings)
    if (f.kind == k) return f;
  throw std::runtime_error("finding missing");
}

// pixelmatch's perceptual YIQ test at its default threshold 0.1 (mapbox/pixelmatch).
int64_t pixelmatch_count(const cv::Mat& a, const cv::Mat& b) {
  const double max_delta = 35215 * 0.1 * 0.1;
  int64_t n = 0;
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      const cv::Vec4b p = a.at<cv::Vec4b>(y, x), q = b.at<cv::Vec4b>(y, x);
      const double r = p[0] - q[0], g = p[1] - q[1], bl = p[2] - q[2];
      const double Y = r * 0.29889531 + g * 0.58662247 + bl * 0.11448223;
      const double I = r * 0.59597799 - g * 0.27417610 - bl * 0.32180189;
      const double Q = r * 0.21147017 - g * 0.52261711 + bl * 0.31114694;
      if (0.5053 * Y * Y + 0.299 * I * I + 0.1957 * Q * Q > max_delta) ++n;
    }
  return n;
}

TEST(BlindSpots, IdenticalFramesAreIdentical) {
  const Result r = run(synth::frame(), synth::frame());
  EXPECT_EQ(r.status, Status::kIdentical);
  EXPECT_EQ(r.ssim, 1.0);
  EXPECT_EQ(r.flip_mean, 0.0);
  EXPECT_TRUE(r.findings.empty());
}

TEST(BlindSpots, OnePixelShiftOfAntiAliasedShapeIsAMatch) {
  const Result r = run(synth::frame(), synth::frame({}, {101, 75}));
  EXPECT_EQ(r.status, Status::kMatch);
  EXPECT_GT(r.changed_pixels, 50);  // the edges really moved
  EXPECT_EQ(r.mismatch_pixels, 0);
}

TEST(BlindSpots, TwoPixelShiftExceedsTheDefaultRadius) {
  const Result r = run(synth::frame(), synth::frame({}, {102, 75}));
  EXPECT_EQ(r.status, Status::kMismatch);
  EXPECT_EQ(r.offset, (std::array<int, 2>{2, 0}));
}

TEST(BlindSpots, GreenDropOf32IsAMismatchThatPixelmatchAndSsimMiss) {
  Shapes dim;
  dim.box = {200, 160 - 32, 40};
  const cv::Mat ref = synth::frame(), sub = synth::frame(dim);
  const Result r = run(ref, sub);
  EXPECT_EQ(r.status, Status::kMismatch);
  EXPECT_GT(r.colour_pixels, 3000);
  EXPECT_EQ(pixelmatch_count(ref, sub), 0);
  EXPECT_GT(r.ssim, 0.98);  // well above any usual SSIM pass mark
}

TEST(BlindSpots, GreenDropBelowTheThresholdIsAMatch) {
  Shapes dim;
  dim.box = {200, 160 - 12, 40};
  EXPECT_EQ(run(synth::frame(), synth::frame(dim)).status, Status::kMatch);
  dim.box = {200, 160 - 13, 40};
  EXPECT_EQ(run(synth::frame(), synth::frame(dim)).status, Status::kMismatch);
}

TEST(BlindSpots, WrongColourIsReportedAsWrongColour) {
  Shapes wrong;
  wrong.box = {60, 200, 40};
  const Result r = run(synth::frame(), synth::frame(wrong));
  EXPECT_EQ(r.status, Status::kMismatch);
  ASSERT_TRUE(has(r, FindingKind::kWrongColour));
  EXPECT_GT(get(r, FindingKind::kWrongColour).delta_e, 20);
  EXPECT_FALSE(has(r, FindingKind::kMissingObject));
  EXPECT_GT(r.iou, 0.99);  // same geometry
}

TEST(BlindSpots, SlightColourChangeIsShadingNotWrongColour) {
  Shapes near;
  near.box = {200, 160, 40 + 16};
  Settings s;
  s.wrong_colour_delta_e = 50;
  const Result r = run(synth::frame(), synth::frame(near), s);
  EXPECT_EQ(r.status, Status::kMismatch);
  EXPECT_TRUE(has(r, FindingKind::kShading));
  s.wrong_colour_delta_e = 1;
  EXPECT_TRUE(has(run(synth::frame(), synth::frame(near), s), FindingKind::kWrongColour));
}

TEST(BlindSpots, MissingObjectCountsUndrawnReferencePixels) {
  Shapes missing;
  missing.with_ball = false;
  const Result r = run(synth::frame(), synth::frame(missing));
  EXPECT_EQ(r.status, Status::kMismatch);
  ASSERT_TRUE(has(r, FindingKind::kMissingObject));
  EXPECT_NEAR(double(get(r, FindingKind::kMissingObject).pixels), 3.14159 * 18 * 18, 150);
  EXPECT_FALSE(has(r, FindingKind::kExtraObject));
}

TEST(BlindSpots, ExtraObjectCountsPixelsDrawnOverBackground) {
  Shapes extra;
  extra.extra_ball = true;
  const Result r = run(synth::frame(), synth::frame(extra));
  EXPECT_EQ(r.status, Status::kMismatch);
  ASSERT_TRUE(has(r, FindingKind::kExtraObject));
  EXPECT_NEAR(double(get(r, FindingKind::kExtraObject).pixels), 3.14159 * 10 * 10, 60);
  EXPECT_FALSE(has(r, FindingKind::kMissingObject));
}

TEST(BlindSpots, MirroredDrawingIsReportedAsMirrored) {
  const Result r = run(synth::frame(), synth::frame({}, {100, 75, -1, 1}));
  EXPECT_EQ(r.status, Status::kMismatch);
  ASSERT_TRUE(has(r, FindingKind::kMirrored));
  EXPECT_EQ(get(r, FindingKind::kMirrored).axis, 'h');
  const Result v = run(synth::frame(), synth::frame({}, {100, 75, 1, -1}));
  ASSERT_TRUE(has(v, FindingKind::kMirrored));
  EXPECT_EQ(get(v, FindingKind::kMirrored).axis, 'v');
}

TEST(BlindSpots, ScaledDrawingIsReportedWithItsFactor) {
  const Result r = run(synth::frame(), synth::frame({}, {100, 75, 1.25, 1.25}));
  EXPECT_EQ(r.status, Status::kMismatch);
  ASSERT_TRUE(has(r, FindingKind::kScaled));
  EXPECT_NEAR(get(r, FindingKind::kScaled).scale_x, 1.25, 0.03);
  EXPECT_FALSE(has(r, FindingKind::kMirrored));
}

TEST(BlindSpots, SevenPixelShiftReadsAsAShiftNotAsEverythingWrong) {
  const Result r = run(synth::frame(), synth::frame({}, {107, 75}));
  EXPECT_EQ(r.status, Status::kMismatch);
  EXPECT_EQ(r.offset, (std::array<int, 2>{7, 0}));
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_EQ(r.findings[0].kind, FindingKind::kShifted);
  EXPECT_EQ(r.aligned_mismatch_pixels, 0);
}

TEST(BlindSpots, ShiftedAndMissingReportsBoth) {
  Shapes missing;
  missing.with_ball = false;
  const Result r = run(synth::frame(), synth::frame(missing, {95, 75}));
  EXPECT_EQ(r.offset, (std::array<int, 2>{-5, 0}));
  EXPECT_TRUE(has(r, FindingKind::kShifted));
  EXPECT_TRUE(has(r, FindingKind::kMissingObject));
}

TEST(BlindSpots, ShiftIsFoundEvenWhenAMissingObjectDominatesTheDifference) {
  // The missing ball is ~80% of the foreground disagreement; the 2-px shift explains the rest.
  Shapes missing;
  missing.with_ball = false;
  const Result r = run(synth::frame(), synth::frame(missing, {102, 75}));
  EXPECT_EQ(r.offset, (std::array<int, 2>{2, 0}));
  EXPECT_TRUE(has(r, FindingKind::kShifted));
  EXPECT_TRUE(has(r, FindingKind::kMissingObject));
}

TEST(Gates, OffsetToleranceForgivesAShiftUpToItsValue) {
  Settings s;
  s.offset_tolerance = 7;
  const Result r = run(synth::frame(), synth::frame({}, {107, 75}), s);
  EXPECT_EQ(r.status, Status::kMatch);
  EXPECT_TRUE(r.offset_forgiven);
  EXPECT_EQ(r.mismatch_pixels, 0);
  s.offset_tolerance = 6;
  EXPECT_EQ(run(synth::frame(), synth::frame({}, {107, 75}), s).status, Status::kMismatch);
}

TEST(Gates, MismatchRatioOnBothSidesOfTheLimit) {
  const cv::Mat ref = synth::frame();
  cv::Mat sub = ref.clone();
  sub(cv::Rect(150, 100, 10, 10)).setTo(cv::Scalar(255, 255, 255, 255));  // 100 of 30000
  Settings s;
  s.max_mismatch_ratio = 100.0 / 30000;
  EXPECT_EQ(run(ref, sub, s).status, Status::kMatch);
  s.max_mismatch_ratio = 99.0 / 30000;
  EXPECT_EQ(run(ref, sub, s).status, Status::kMismatch);
}

TEST(Gates, OptionalSsimFlipAndIouGates) {
  const cv::Mat ref = synth::frame();
  cv::Mat sub = ref.clone();
  sub(cv::Rect(150, 100, 5, 5)).setTo(cv::Scalar(255, 255, 255, 255));
  Settings s;
  s.max_mismatch_ratio = 1;
  const Result base = run(ref, sub, s);
  ASSERT_EQ(base.status, Status::kMatch);
  s.min_ssim = base.ssim;
  EXPECT_EQ(run(ref, sub, s).status, Status::kMatch);
  s.min_ssim = base.ssim + 1e-6;
  EXPECT_EQ(run(ref, sub, s).failed_gates, std::vector<std::string>{"ssim"});
  s.min_ssim.reset();
  s.max_flip_mean = base.flip_mean;
  EXPECT_EQ(run(ref, sub, s).status, Status::kMatch);
  s.max_flip_mean = base.flip_mean * 0.999;
  EXPECT_EQ(run(ref, sub, s).failed_gates, std::vector<std::string>{"flip_mean"});
  s.max_flip_mean.reset();
  s.min_iou = base.iou;
  EXPECT_EQ(run(ref, sub, s).status, Status::kMatch);
  s.min_iou = base.iou + 1e-6;
  EXPECT_EQ(run(ref, sub, s).failed_gates, std::vector<std::string>{"iou"});
}

TEST(Masks, IgnoreRegionHidesADifference) {
  Shapes missing;
  missing.with_ball = false;
  Settings s;
  s.ignore = {{110, 40, 50, 50}};  // the ball spans x 117..153, y 47..83
  const Result r = run(synth::frame(), synth::frame(missing), s);
  EXPECT_EQ(r.status, Status::kIdentical);
  EXPECT_EQ(r.compared_pixels, 30000 - 2500);
  s.ignore = {{126, 40, 50, 50}};  // leaves part of the ball compared
  EXPECT_EQ(run(synth::frame(), synth::frame(missing), s).status, Status::kMismatch);
}

TEST(Masks, CareMaskImageIgnoresBlackPixels) {
  Shapes missing;
  missing.with_ball = false;
  cv::Mat care(150, 200, CV_8UC3, cv::Scalar(255, 255, 255));
  care(cv::Rect(110, 40, 50, 50)).setTo(cv::Scalar(0, 0, 0));
  Settings s;
  s.evidence = false;
  EXPECT_EQ(compare_images(synth::frame(), synth::frame(missing), s, care).result.status,
            Status::kIdentical);
  EXPECT_THROW(compare_images(synth::frame(), synth::frame(), s, cv::Mat(10, 10, CV_8U)),
               SettingsError);
}

TEST(OddInputs, SizeMismatchIsAStatusNotACrash) {
  const Comparison c = compare_images(synth::frame(), cv::Mat(10, 7, CV_8UC4), Settings{});
  EXPECT_EQ(c.result.status, Status::kSizeMismatch);
  EXPECT_EQ(c.result.sub_size, cv::Size(7, 10));
  EXPECT_FALSE(c.evidence.side_by_side.empty());
  EXPECT_EQ(run(cv::Mat(), synth::frame()).status, Status::kSizeMismatch);
}

TEST(OddInputs, EmptyAgainstEmptyIsIdentical) {
  EXPECT_EQ(run(cv::Mat(), cv::Mat()).status, Status::kIdentical);
}

TEST(OddInputs, TinyAndOddSizes) {
  for (cv::Size sz : {cv::Size(1, 1), cv::Size(3, 7), cv::Size(65, 1), cv::Size(1, 129)}) {
    cv::Mat a(sz, CV_8UC4, cv::Scalar(0, 0, 0, 255)), b = a.clone();
    b.at<cv::Vec4b>(0, 0) = {255, 255, 255, 255};
    const Comparison c = compare_images(a, b, Settings{});
    EXPECT_EQ(c.result.status, Status::kMismatch) << sz;
    EXPECT_EQ(c.result.mismatch_pixels, 1) << sz;
    EXPECT_EQ(c.evidence.diff.size(), sz);
  }
}

TEST(OddInputs, GreyRgbAndSixteenBitInputsAreConverted) {
  cv::Mat grey(20, 20, CV_8U, cv::Scalar(90)), rgb, wide;
  cv::cvtColor(grey, rgb, cv::COLOR_GRAY2RGB);
  grey.convertTo(wide, CV_16U, 257);
  EXPECT_EQ(run(grey, rgb).status, Status::kIdentical);
  EXPECT_EQ(run(grey, wide).status, Status::kIdentical);
}

TEST(OddInputs, AlphaDifferencesCountOnlyWhenRequested) {
  const cv::Mat a = synth::frame();
  cv::Mat c = a.clone();
  std::vector<cv::Mat> ch;
  cv::split(c, ch);
  ch[3].setTo(0);
  cv::merge(ch, c);
  EXPECT_EQ(run(a, c).status, Status::kIdentical);
  Settings s;
  s.compare_alpha = true;
  EXPECT_EQ(run(a, c, s).status, Status::kMismatch);
}

TEST(Evidence, DiffMarksMissingExtraAndColourDifferently) {
  Shapes changed;
  changed.with_ball = false;
  changed.extra_ball = true;
  changed.box = {60, 200, 40};
  const Comparison c = compare_images(synth::frame(), synth::frame(changed), Settings{});
  const cv::Mat& d = c.evidence.diff;
  EXPECT_EQ(d.at<cv::Vec4b>(65, 135), (cv::Vec4b{0, 90, 255, 255}));  // ball centre: missing
  EXPECT_EQ(d.at<cv::Vec4b>(30, 30), (cv::Vec4b{0, 170, 0, 255}));    // extra ball
  EXPECT_EQ(d.at<cv::Vec4b>(75, 80), (cv::Vec4b{230, 0, 0, 255}));    // box colour
  const cv::Vec4b calm = d.at<cv::Vec4b>(140, 190);
  EXPECT_EQ(calm[0], calm[1]);  // untouched background is grey
  EXPECT_GE(calm[0], 160);
  EXPECT_EQ(c.evidence.flip_heatmap.size(), d.size());
  EXPECT_EQ(c.evidence.side_by_side.cols, 3 * 200 + 2 * 4);
  EXPECT_EQ(cv::countNonZero(c.evidence.error_mask), c.result.mismatch_pixels);
}

TEST(Evidence, OnlyTheKindsACallerShowsAreRendered) {
  Shapes changed;
  changed.box = {60, 200, 40};
  const EvidenceKinds grade_kinds{.heatmap = false, .of_identical = false};
  const Comparison differ =
      compare_images(synth::frame(), synth::frame(changed), Settings{}, {}, grade_kinds);
  EXPECT_FALSE(differ.evidence.diff.empty());
  EXPECT_FALSE(differ.evidence.side_by_side.empty());
  EXPECT_TRUE(differ.evidence.flip_heatmap.empty());
  // An identical pair: its figures as ever, no picture of the difference there is not.
  const Comparison same = compare_images(synth::frame(), synth::frame(), Settings{}, {}, grade_kinds);
  EXPECT_EQ(same.result.status, Status::kIdentical);
  EXPECT_DOUBLE_EQ(same.result.ssim, 1.0);
  EXPECT_TRUE(same.evidence.diff.empty());
  EXPECT_TRUE(same.evidence.side_by_side.empty());
  EXPECT_FALSE(same.evidence.error_mask.empty());
  // By default everything, an identical pair's included (glgrade compare --out).
  const Comparison all = compare_images(synth::frame(), synth::frame(), Settings{});
  EXPECT_FALSE(all.evidence.diff.empty());
  EXPECT_FALSE(all.evidence.flip_heatmap.empty());
  EXPECT_FALSE(all.evidence.side_by_side.empty());
}

}  // namespace
}  // namespace glgrade::compare
