#include "harness/compare/report.h"

#include <gtest/gtest.h>

#include "synth.h"

namespace glgrade::compare {
namespace {

Result run(const cv::Mat& ref, const cv::Mat& sub) {
  Settings s;
  s.evidence = false;
  return compare_images(ref, sub, s).result;
}

TEST(Report, JsonCarriesTheFiguresTheCliPromises) {
  const auto j = to_json(run(synth::frame(), synth::frame({}, {107, 75})));
  EXPECT_EQ(j["status"], "mismatch");
  EXPECT_EQ(j["offset"], nlohmann::json::array({7, 0}));
  for (const char* key : {"mismatch_ratio", "ssim", "flip_mean", "iou"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(j[key].is_number()) << key;
  }
  EXPECT_FALSE(j.contains("evidence"));
  EXPECT_EQ(j["findings"][0]["kind"], "shifted");
}

TEST(Report, ShiftSummaryInEnglishAndRomanian) {
  const Result r = run(synth::frame(), synth::frame({}, {107, 75}));
  EXPECT_NE(summary(r, Language::kEnglish).find("drawing shifted 7 px right"), std::string::npos);
  EXPECT_NE(summary(r, Language::kRomanian).find("desenul este deplasat cu 7 px la dreapta"),
            std::string::npos);
  const Result up_left = run(synth::frame(), synth::frame({}, {97, 71}));
  EXPECT_NE(summary(up_left, Language::kEnglish).find("3 px left and 4 px up"), std::string::npos);
  EXPECT_NE(summary(up_left, Language::kRomanian).find("cu 3 px la stânga și cu 4 px în sus"),
            std::string::npos);
}

TEST(Report, MissingObjectSummaryGivesThePixelCount) {
  synth::Shapes missing;
  missing.with_ball = false;
  const Result r = run(synth::frame(), synth::frame(missing));
  const std::string px = std::to_string(r.missing_pixels);
  EXPECT_NE(
      summary(r, Language::kEnglish).find("missing object: " + px + " reference pixels not drawn"),
      std::string::npos);
  EXPECT_NE(summary(r, Language::kRomanian).find("obiect lipsă: " + px), std::string::npos);
}

TEST(Report, MismatchOnTheIouGateAloneSaysSoNotOnlyThatNoPixelDiffers) {
  synth::Shapes missing;
  missing.with_ball = false;
  Settings s;
  s.evidence = false;
  s.threshold.fill(255);  // colour-blind: no pixel can differ, only the IoU gate can fail
  s.min_iou = 0.999;
  const Result r = compare_images(synth::frame(), synth::frame(missing), s).result;
  ASSERT_EQ(r.status, Status::kMismatch);
  ASSERT_EQ(r.failed_gates, std::vector<std::string>{"iou"});
  const std::string en = summary(r, Language::kEnglish), ro = summary(r, Language::kRomanian);
  EXPECT_NE(en.find("the drawn areas overlap only"), std::string::npos) << en;
  EXPECT_EQ(en.find("% of pixels differ"), std::string::npos) << en;
  EXPECT_EQ(en.find("0 pixels differ"), std::string::npos) << en;
  EXPECT_NE(ro.find("zonele desenate se suprapun doar"), std::string::npos) << ro;
}

TEST(Report, MismatchOnThePixelRatioStillGivesThePercentage) {
  const Result r = run(synth::frame(), synth::frame({}, {107, 75}));
  ASSERT_EQ(r.failed_gates, std::vector<std::string>{"mismatch_ratio"});
  EXPECT_NE(summary(r, Language::kEnglish).find("% of pixels differ)"), std::string::npos);
  EXPECT_EQ(summary(r, Language::kEnglish).find("overlap"), std::string::npos);
}

TEST(Report, RomanianUsesDecimalComma) {
  Finding f{FindingKind::kScaled};
  f.scale_x = f.scale_y = 1.25;
  EXPECT_EQ(describe(f, Language::kRomanian), "desenul este scalat de 1,25 ori");
  EXPECT_EQ(describe(f, Language::kEnglish), "drawing scaled by 1.25x");
}

TEST(Report, SizeMismatchHasNullFigures) {
  const auto j = to_json(run(synth::frame(), cv::Mat(3, 3, CV_8UC4)));
  EXPECT_EQ(j["status"], "size_mismatch");
  EXPECT_TRUE(j["ssim"].is_null());
  EXPECT_TRUE(j["offset"].is_null());
  EXPECT_NE(j["summary"]["en"].get<std::string>().find("3x3"), std::string::npos);
}

TEST(Report, EvidencePathsAppearWhenGiven) {
  const auto j = to_json(run(synth::frame(), synth::frame()), {{"diff", "out/diff.png"}});
  EXPECT_EQ(j["evidence"]["diff"], "out/diff.png");
}

}  // namespace
}  // namespace glgrade::compare
