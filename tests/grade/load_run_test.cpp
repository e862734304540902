// grade::load_run with the pixels a run kept (run::Options::frames): a frame is taken from them
// rather than decoded from the PNG the run wrote, only where that PNG is there, and any other
// frame is read from its file as before.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>

#include "fixtures.h"
#include "harness/compare/image_io.h"
#include "harness/grade/pipeline.h"
#include "run/results.h"

namespace glgrade::grade {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

run::Frame frame_of(const std::string& name, const cv::Mat& rgba) {
  run::Frame f;
  f.name = name;
  f.width = rgba.cols;
  f.height = rgba.rows;
  f.rgba.assign(rgba.data, rgba.data + rgba.total() * 4);
  return f;
}

json capture(const std::string& name) {
  return {{"name", name}, {"file", name + ".png"}, {"width", 40}, {"height", 30}};
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST(LoadRunTest, AFrameKeptByTheRunIsTakenAndTheOthersAreReadFromTheirFiles) {
  testing::RubricDir dir;
  const cv::Mat red = testing::frame_with_rect({40, 30}, {5, 5, 10, 10}, {255, 0, 0});
  const cv::Mat blue = testing::frame_with_rect({40, 30}, {5, 5, 10, 10}, {0, 0, 255});
  compare::save_png(dir.root() + "/kept.png", red);
  compare::save_png(dir.root() + "/read.png", red);
  // The kept pixels differ from the file on purpose, so that the test sees which was taken.
  const std::vector<run::Frame> pixels = {frame_of("kept", blue)};
  ScenarioRun s = load_run(dir.root(), testing::finished_run({capture("kept"), capture("read")}),
                           &pixels);
  ASSERT_EQ(s.frames.count("kept"), 1u);
  ASSERT_EQ(s.frames.count("read"), 1u);
  EXPECT_TRUE(same(s.frames.at("kept"), blue));
  EXPECT_TRUE(same(s.frames.at("read"), red));
  EXPECT_EQ(s.frame_files.at("kept"), dir.root() + "/kept.png");
}

TEST(LoadRunTest, AKeptFrameWhosePngWasNotWrittenIsNotAFrame) {
  testing::RubricDir dir;
  const cv::Mat blue = testing::frame_with_rect({40, 30}, {5, 5, 10, 10}, {0, 0, 255});
  const std::vector<run::Frame> pixels = {frame_of("lost", blue)};
  ScenarioRun s = load_run(dir.root(), testing::finished_run(json::array({capture("lost")})), &pixels);
  EXPECT_EQ(s.frames.count("lost"), 0u);
  EXPECT_EQ(s.frame_files.count("lost"), 0u);
}

TEST(LoadRunTest, KeptPixelsOfTheWrongSizeAreNotTakenForTheFrame) {
  testing::RubricDir dir;
  const cv::Mat red = testing::frame_with_rect({40, 30}, {5, 5, 10, 10}, {255, 0, 0});
  compare::save_png(dir.root() + "/short.png", red);
  run::Frame f = frame_of("short", red);
  f.rgba.resize(f.rgba.size() - 4);
  const std::vector<run::Frame> pixels = {f};
  ScenarioRun s = load_run(dir.root(), testing::finished_run(json::array({capture("short")})), &pixels);
  ASSERT_EQ(s.frames.count("short"), 1u);
  EXPECT_TRUE(same(s.frames.at("short"), red));
}

}  // namespace
}  // namespace glgrade::grade
