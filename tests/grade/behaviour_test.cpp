// Behaviour checks on synthetic frames, each on both sides of its threshold.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "fixtures.h"
#include "harness/grade/criteria.h"

namespace glgrade::grade {
namespace {
using testing::frame_with_rect;
using K = BehaviourSpec::Kind;

const cv::Size kSize(200, 150);

struct Check {
  BehaviourSpec spec;
  std::map<std::string, Frame> frames;

  explicit Check(K kind) {
    spec.kind = kind;
    spec.a = "a";
  }
  Check& from_to() {
    spec.b = "b";
    return *this;
  }
  Check& frame(const std::string& name, const cv::Mat& m) {
    frames[name] = Frame{m, ""};
    return *this;
  }
  CriterionResult run(const Text& context = {}) {
    CriterionResult r;
    r.max_points = 3;
    grade_behaviour(spec, frames, context, r);
    return r;
  }
};

TEST(BehaviourTest, MovedUpPassesAtTheMinimumAndFailsBelowIt) {
  Check c(K::moved);
  c.from_to().spec.direction = "up";
  c.spec.min_px = 5;
  c.frame("a", frame_with_rect(kSize, {50, 60, 20, 20}));
  c.frame("b", frame_with_rect(kSize, {50, 55, 20, 20}));
  CriterionResult ok = c.run();
  EXPECT_EQ(ok.status, Status::passed);
  EXPECT_EQ(ok.points, 3);
  c.frame("b", frame_with_rect(kSize, {50, 56, 20, 20}));  // 4 px
  EXPECT_EQ(c.run().status, Status::failed);
}

TEST(BehaviourTest, MovedTheWrongWaySaysWhereAndWhatWasExpected) {
  Check c(K::moved);
  c.from_to().spec.direction = "up";
  c.spec.min_px = 5;
  c.frame("a", frame_with_rect(kSize, {50, 60, 20, 20}));
  c.frame("b", frame_with_rect(kSize, {50, 70, 20, 20}));
  const CriterionResult r = c.run({"apăsarea tastei UP", "pressing UP"});
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_EQ(r.points, 0);
  EXPECT_EQ(r.feedback.en,
            "After pressing UP (captures `a` → `b`) the drawing moved 10 px down (expected up, at "
            "least 5 px).");
  EXPECT_NE(r.feedback.ro.find("10 px în jos"), std::string::npos) << r.feedback.ro;
  EXPECT_EQ(r.figures["dy"], 10.0);
}

TEST(BehaviourTest, AMoveMostlySidewaysIsNotAMoveUp) {
  Check c(K::moved);
  c.from_to().spec.direction = "up";
  c.spec.min_px = 5;
  c.frame("a", frame_with_rect(kSize, {50, 60, 20, 20}));
  c.frame("b", frame_with_rect(kSize, {80, 54, 20, 20}));  // 6 up, 30 right
  EXPECT_EQ(c.run().status, Status::failed);
  c.spec.max_off_axis_px = 40;
  EXPECT_EQ(c.run().status, Status::passed);
}

TEST(BehaviourTest, StillAllowsOnlyMaxPx) {
  Check c(K::still);
  c.from_to().spec.max_px = 2;
  c.frame("a", frame_with_rect(kSize, {50, 60, 20, 20}));
  c.frame("b", frame_with_rect(kSize, {52, 60, 20, 20}));
  EXPECT_EQ(c.run().status, Status::passed);
  c.frame("b", frame_with_rect(kSize, {53, 60, 20, 20}));
  EXPECT_EQ(c.run().status, Status::failed);
}

TEST(BehaviourTest, AnEmptyFrameCannotHaveMoved) {
  Check c(K::moved);
  c.from_to();
  c.frame("a", frame_with_rect(kSize, {50, 60, 20, 20}));
  c.frame("b", cv::Mat(kSize, CV_8UC4, cv::Scalar(255, 255, 255, 255)));
  const CriterionResult r = c.run();
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_EQ(r.feedback.en, "Capture `b` shows nothing but the background.");
}

TEST(BehaviourTest, DiffersNeedsBothPixelsAndAFractionOfTheDrawing) {
  Check c(K::differs);
  c.from_to().spec.min_px = 50;
  c.spec.min_fraction = 0.1;
  cv::Mat a = frame_with_rect(kSize, {50, 50, 40, 40});
  cv::Mat b = a.clone();
  cv::rectangle(b, cv::Rect(50, 50, 40, 4), cv::Scalar(0, 255, 0, 255), cv::FILLED);  // 160 px
  c.frame("a", a).frame("b", b);
  EXPECT_EQ(c.run().status, Status::passed);  // 160 px, 10 % of 1600
  c.spec.min_fraction = 0.11;
  EXPECT_EQ(c.run().status, Status::failed);
  c.frame("b", a.clone());
  c.spec.min_fraction = 0;
  const CriterionResult same = c.run();
  EXPECT_EQ(same.status, Status::failed);
  EXPECT_EQ(same.feedback.en, "Captures `a` and `b` are identical: nothing changed.");
}

TEST(BehaviourTest, SameForgivesWhatTheComparisonForgives) {
  Check c(K::same);
  c.from_to();
  c.frame("a", frame_with_rect(kSize, {50, 50, 40, 40}));
  c.frame("b", frame_with_rect(kSize, {50, 50, 40, 40}));
  EXPECT_EQ(c.run().status, Status::passed);
  c.frame("b", frame_with_rect(kSize, {60, 50, 40, 40}));
  EXPECT_EQ(c.run().status, Status::failed);
}

TEST(BehaviourTest, ColoursCountsHuesNotShades) {
  Check c(K::colours);
  c.spec.min = 3;
  c.spec.min_px = 100;
  cv::Mat m(kSize, CV_8UC4, cv::Scalar(0, 0, 0, 255));
  // Red in two shades (one colour), green, blue.
  cv::rectangle(m, cv::Rect(10, 10, 20, 20), cv::Scalar(200, 0, 0, 255), cv::FILLED);
  cv::rectangle(m, cv::Rect(30, 10, 20, 20), cv::Scalar(120, 10, 0, 255), cv::FILLED);
  cv::rectangle(m, cv::Rect(60, 10, 20, 20), cv::Scalar(0, 200, 0, 255), cv::FILLED);
  c.frame("a", m);
  CriterionResult r = c.run();
  EXPECT_EQ(r.figures["colours"], 2);
  EXPECT_EQ(r.status, Status::failed);
  cv::rectangle(m, cv::Rect(90, 10, 20, 20), cv::Scalar(0, 0, 200, 255), cv::FILLED);
  r = c.run();
  EXPECT_EQ(r.figures["colours"], 3);
  EXPECT_EQ(r.status, Status::passed);
  cv::rectangle(m, cv::Rect(120, 10, 4, 4), cv::Scalar(200, 200, 0, 255), cv::FILLED);  // 16 px
  EXPECT_EQ(c.run().figures["colours"], 3);  // below min_px
}

TEST(BehaviourTest, CoversARegion) {
  Check c(K::covers);
  c.spec.region = {0, 0, 0.5, 1};
  c.spec.min_fraction = 0.2;
  c.frame("a", frame_with_rect(kSize, {0, 0, 20, 150}));  // 20 of 100 columns: 0.2
  EXPECT_EQ(c.run().status, Status::passed);
  c.frame("a", frame_with_rect(kSize, {0, 0, 19, 150}));
  EXPECT_EQ(c.run().status, Status::failed);
}

TEST(BehaviourTest, AspectOfTheDrawing) {
  Check c(K::aspect);
  c.spec.min = 0.95;
  c.spec.max = 1.05;
  c.frame("a", frame_with_rect(kSize, {10, 10, 60, 60}));
  EXPECT_EQ(c.run().status, Status::passed);
  c.frame("a", frame_with_rect(kSize, {10, 10, 90, 60}));
  const CriterionResult r = c.run();
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_DOUBLE_EQ(r.figures["aspect"].get<double>(), 1.5);
}

TEST(BehaviourTest, ColourAtWithinTolerance) {
  Check c(K::colour_at);
  c.spec.point = {0.5, 0.5};
  c.spec.rgb = {191, 64, 0};
  c.spec.tolerance = 2;
  cv::Mat m(kSize, CV_8UC4, cv::Scalar(193, 64, 0, 255));
  c.frame("a", m);
  EXPECT_EQ(c.run().status, Status::passed);
  m.setTo(cv::Scalar(194, 64, 0, 255));
  EXPECT_EQ(c.run().status, Status::failed);
}

TEST(BehaviourTest, ComponentsCountsSeparateParts) {
  Check c(K::components);
  c.spec.min = 2;
  c.spec.max = 2;
  c.spec.min_px = 30;
  cv::Mat m = frame_with_rect(kSize, {10, 10, 10, 10});
  cv::rectangle(m, cv::Rect(50, 10, 10, 10), cv::Scalar(0, 0, 255, 255), cv::FILLED);
  cv::rectangle(m, cv::Rect(90, 10, 3, 3), cv::Scalar(0, 0, 255, 255), cv::FILLED);  // 9 px
  c.frame("a", m);
  EXPECT_EQ(c.run().status, Status::passed);
  cv::rectangle(m, cv::Rect(120, 10, 10, 10), cv::Scalar(0, 0, 255, 255), cv::FILLED);
  EXPECT_EQ(c.run().status, Status::failed);
}

TEST(BehaviourTest, ShadedNeedsBrightnessLevels) {
  Check c(K::shaded);
  c.spec.min = 16;
  cv::Mat m(kSize, CV_8UC4, cv::Scalar(0, 0, 0, 255));
  for (int i = 0; i < 16; ++i)
    cv::rectangle(m, cv::Rect(10 + 5 * i, 10, 5, 20), cv::Scalar(60 + 10 * i, 0, 0, 255), cv::FILLED);
  c.frame("a", m);
  EXPECT_EQ(c.run().status, Status::passed);
  c.spec.min = 17;
  EXPECT_EQ(c.run().status, Status::failed);
}

TEST(BehaviourTest, AreaRatio) {
  Check c(K::area_ratio);
  c.from_to().spec.min = 1.9;
  c.spec.max = 2.1;
  c.frame("a", frame_with_rect(kSize, {10, 10, 20, 20}));
  c.frame("b", frame_with_rect(kSize, {10, 10, 40, 20}));
  EXPECT_EQ(c.run().status, Status::passed);
  c.frame("b", frame_with_rect(kSize, {10, 10, 20, 20}));
  EXPECT_EQ(c.run().status, Status::failed);
}

TEST(BehaviourTest, AMissingCaptureIsNamed) {
  Check c(K::moved);
  c.from_to();
  c.frame("a", frame_with_rect(kSize, {10, 10, 20, 20}));
  const CriterionResult r = c.run();
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_EQ(r.feedback.en, "Capture `b` is missing.");
}

}  // namespace
}  // namespace glgrade::grade
