#include "harness/compare/settings.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace glgrade::compare {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_settings(text);
  } catch (const SettingsError& e) {
    return e.what();
  }
  return "";
}

TEST(Settings, EmptyObjectGivesDocumentedDefaults) {
  const Settings s = parse_settings("{}");
  EXPECT_EQ(s.threshold, (std::array<int, 4>{12, 12, 12, 12}));
  EXPECT_EQ(s.search_radius, 1);
  EXPECT_FALSE(s.compare_alpha);
  EXPECT_DOUBLE_EQ(s.max_mismatch_ratio, 0.001);
  EXPECT_FALSE(s.min_ssim.has_value());
  EXPECT_DOUBLE_EQ(s.ppd, 67.0);
  EXPECT_FALSE(s.background.has_value());
  EXPECT_EQ(s.max_offset, 32);
  EXPECT_EQ(s.offset_tolerance, 0);
}

TEST(Settings, UnknownKeyIsRejectedByName) {
  EXPECT_NE(error_of(R"({"treshold": 10})").find("'treshold'"), std::string::npos);
}

TEST(Settings, OutOfRangeValueNamesKeyAndRange) {
  const std::string e = error_of(R"({"search_radius": 17})");
  EXPECT_NE(e.find("'search_radius'"), std::string::npos);
  EXPECT_NE(e.find("[0, 16]"), std::string::npos);
  EXPECT_EQ(error_of(R"({"search_radius": 16})"), "");
  EXPECT_NE(error_of(R"({"max_mismatch_ratio": 1.5})"), "");
  EXPECT_EQ(error_of(R"({"max_mismatch_ratio": 1.0})"), "");
  EXPECT_NE(error_of(R"({"threshold": 256})"), "");
  EXPECT_EQ(error_of(R"({"threshold": 255})"), "");
}

TEST(Settings, WrongTypeIsRejected) {
  EXPECT_NE(error_of(R"({"threshold": "high"})").find("'threshold'"), std::string::npos);
  EXPECT_NE(error_of(R"({"compare_alpha": 1})").find("'compare_alpha'"), std::string::npos);
  EXPECT_NE(error_of(R"({"search_radius": 1.5})"), "");
  EXPECT_NE(error_of("[1, 2]"), "");
  EXPECT_NE(error_of("{not json"), "");
}

TEST(Settings, ThresholdAcceptsScalarOrPerChannel) {
  EXPECT_EQ(parse_settings(R"({"threshold": 5})").threshold, (std::array<int, 4>{5, 5, 5, 5}));
  EXPECT_EQ(parse_settings(R"({"threshold": [1, 2, 3, 4]})").threshold,
            (std::array<int, 4>{1, 2, 3, 4}));
  EXPECT_NE(error_of(R"({"threshold": [1, 2]})"), "");
}

TEST(Settings, IgnoreRegionsInBothForms) {
  const Settings s =
      parse_settings(R"({"ignore": [[1, 2, 3, 4], {"x": 5, "y": 6, "w": 7, "h": 8}]})");
  ASSERT_EQ(s.ignore.size(), 2u);
  EXPECT_EQ(s.ignore[1].x, 5);
  EXPECT_EQ(s.ignore[1].h, 8);
  EXPECT_NE(error_of(R"({"ignore": [{"x": 1, "y": 1, "w": 1}]})").find("'h'"), std::string::npos);
  EXPECT_NE(error_of(R"({"ignore": [[0, 0, -1, 4]]})"), "");
}

TEST(Settings, OptionalGatesAcceptNullAndNumbers) {
  const Settings s = parse_settings(R"({"min_ssim": 0.9, "max_flip_mean": null, "min_iou": 0.5})");
  EXPECT_DOUBLE_EQ(*s.min_ssim, 0.9);
  EXPECT_FALSE(s.max_flip_mean.has_value());
  EXPECT_NE(error_of(R"({"max_flip_mean": 2})"), "");
}

TEST(Settings, BackgroundIsAutoOrRgb) {
  EXPECT_FALSE(parse_settings(R"({"background": "auto"})").background.has_value());
  EXPECT_EQ(*parse_settings(R"({"background": [1, 2, 3]})").background,
            (std::array<int, 3>{1, 2, 3}));
  EXPECT_NE(error_of(R"({"background": "white"})"), "");
}

TEST(Settings, OffsetToleranceMayNotExceedSearchRange) {
  EXPECT_NE(error_of(R"({"max_offset": 4, "offset_tolerance": 5})").find("'offset_tolerance'"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"max_offset": 5, "offset_tolerance": 5})"), "");
}

TEST(Settings, RoundTripsThroughJson) {
  Settings s = parse_settings(
      R"({"threshold": [1, 2, 3, 4], "ignore": [[1, 2, 3, 4]], "min_iou": 0.5, "background": [9, 8, 7]})");
  const Settings back = to_json(s).get<Settings>();
  EXPECT_EQ(back.threshold, s.threshold);
  EXPECT_EQ(back.ignore.size(), 1u);
  EXPECT_EQ(*back.background, *s.background);
  EXPECT_DOUBLE_EQ(*back.min_iou, 0.5);
}

}  // namespace
}  // namespace glgrade::compare
