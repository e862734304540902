// Image criteria: full points when the comparison matches, a curve's share below that, never
// full marks for a frame that fails the gates.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "harness/grade/criteria.h"

namespace glgrade::grade {
namespace {
using testing::frame_with_rect;

const cv::Size kSize(200, 150);

CriterionResult run(const ImageSpec& spec, const cv::Mat& ref, const cv::Mat& sub,
                    bool all_evidence = false) {
  CriterionResult r;
  r.max_points = 4;
  grade_image(spec, Frame{ref, ""}, Frame{sub, ""}, cv::Mat(), r, all_evidence);
  return r;
}

std::vector<std::string> roles(const CriterionResult& r) {
  std::vector<std::string> out;
  for (const EvidenceImage& e : r.evidence) out.push_back(e.role);
  return out;
}

TEST(ImageCriterionTest, AMatchingFrameGetsEveryPointAndTheFourEvidenceImages) {
  ImageSpec s;
  s.capture = "initial";
  const cv::Mat ref = frame_with_rect(kSize, {50, 50, 40, 40});
  cv::Mat sub = ref.clone();
  sub.at<cv::Vec4b>(60, 60)[0] ^= 4;  // one pixel, within the threshold: a match, not identical
  const CriterionResult r = run(s, ref, sub);
  EXPECT_EQ(r.status, Status::passed);
  EXPECT_EQ(r.points, 4);
  EXPECT_EQ(r.figures["status"], "match");
  EXPECT_EQ(roles(r), (std::vector<std::string>{"reference", "submission", "diff", "strip"}));
}

TEST(ImageCriterionTest, AnIdenticalFrameShowsTheTwoFramesAndNoDifferencePictureOfNothing) {
  ImageSpec s;
  s.capture = "initial";
  const cv::Mat ref = frame_with_rect(kSize, {50, 50, 40, 40});
  const CriterionResult r = run(s, ref, ref.clone());
  EXPECT_EQ(r.status, Status::passed);
  EXPECT_EQ(r.points, 4);
  EXPECT_EQ(r.figures["status"], "identical");
  EXPECT_EQ(roles(r), (std::vector<std::string>{"reference", "submission"}));
  // Asked for everything, the identical pair's difference picture and strip are made too.
  EXPECT_EQ(roles(run(s, ref, ref.clone(), /*all_evidence=*/true)),
            (std::vector<std::string>{"reference", "submission", "diff", "strip"}));
}

TEST(ImageCriterionTest, WithoutACurveAMismatchGetsNothing) {
  ImageSpec s;
  s.capture = "initial";
  const CriterionResult r = run(s, frame_with_rect(kSize, {50, 50, 40, 40}),
                                frame_with_rect(kSize, {56, 50, 40, 40}));
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_EQ(r.points, 0);
  EXPECT_NE(r.feedback.en.find("drawing shifted 6 px right"), std::string::npos) << r.feedback.en;
}

TEST(ImageCriterionTest, TheCurveGivesPartialCreditCappedBelowFull) {
  ImageSpec s;
  s.capture = "initial";
  s.partial = CreditCurve{"iou", {{0.5, 0.0}, {0.9, 1.0}}};
  // Shifted by 6 of 40 px: IoU = 34*40 / (46*40) = 0.739.
  const CriterionResult r = run(s, frame_with_rect(kSize, {50, 50, 40, 40}),
                                frame_with_rect(kSize, {56, 50, 40, 40}));
  EXPECT_EQ(r.status, Status::partial);
  EXPECT_NEAR(r.points, 4 * (0.739 - 0.5) / 0.4, 0.05);
  // Nearly the same drawing: the curve says 1, the gates say no: 0.9 of the points.
  const CriterionResult near = run(s, frame_with_rect(kSize, {50, 50, 40, 40}),
                                   frame_with_rect(kSize, {52, 50, 40, 40}));
  EXPECT_EQ(near.status, Status::partial);
  EXPECT_DOUBLE_EQ(near.points, 3.6);
}

TEST(ImageCriterionTest, AFrameOfAnotherSizeFailsAndSaysBothSizes) {
  ImageSpec s;
  s.capture = "initial";
  s.partial = CreditCurve{"iou", {{0.0, 0.5}, {1.0, 1.0}}};
  const CriterionResult r = run(s, frame_with_rect(kSize, {50, 50, 40, 40}),
                                frame_with_rect({300, 200}, {50, 50, 40, 40}));
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_EQ(r.points, 0);
  EXPECT_NE(r.feedback.en.find("300x200"), std::string::npos) << r.feedback.en;
}

TEST(ImageCriterionTest, AnExistingFileIsCopiedNotEncodedAgain) {
  ImageSpec s;
  s.capture = "initial";
  const cv::Mat ref = frame_with_rect(kSize, {50, 50, 40, 40});
  CriterionResult r;
  r.max_points = 1;
  grade_image(s, Frame{ref, "/cache/initial.png"}, Frame{ref, "/runs/initial.png"}, cv::Mat(), r);
  EXPECT_EQ(r.evidence[0].file, "/cache/initial.png");
  EXPECT_TRUE(r.evidence[0].image.empty());
  EXPECT_EQ(r.evidence[1].file, "/runs/initial.png");
}

}  // namespace
}  // namespace glgrade::grade
