#include "harness/compare/cli.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/compare/image_io.h"
#include "synth.h"

namespace glgrade::compare {
namespace {

namespace fs = std::filesystem;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("glgrade-compare-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    save_png(path("ref.png"), synth::frame());
    save_png(path("sub.png"), synth::frame({}, {107, 75}));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }
  int run(std::vector<std::string> args) {
    out_.str("");
    err_.str("");
    return run_cli(args, out_, err_);
  }
  fs::path dir_;
  std::ostringstream out_, err_;
};

TEST_F(Cli, PrintsJsonAndExitsZeroWhateverTheStatus) {
  ASSERT_EQ(run({path("ref.png"), path("sub.png")}), 0) << err_.str();
  const auto j = nlohmann::json::parse(out_.str());
  EXPECT_EQ(j["status"], "mismatch");
  EXPECT_EQ(j["offset"], nlohmann::json::array({7, 0}));
  EXPECT_FALSE(j.contains("evidence"));
}

TEST_F(Cli, OutDirectoryReceivesEvidence) {
  ASSERT_EQ(run({path("ref.png"), path("sub.png"), "--out", path("ev")}), 0) << err_.str();
  const auto j = nlohmann::json::parse(out_.str());
  for (const char* name : {"diff", "flip", "side_by_side"}) {
    ASSERT_TRUE(j["evidence"].contains(name)) << name;
    const cv::Mat img = load_rgba8(j["evidence"][name]);
    EXPECT_GE(img.cols, 200) << name;
  }
}

TEST_F(Cli, SettingsApplyAndMaskIsRelativeToTheSettingsFile) {
  write("s.json", R"({"offset_tolerance": 7})");
  ASSERT_EQ(run({path("ref.png"), path("sub.png"), "--settings=" + path("s.json")}), 0);
  EXPECT_EQ(nlohmann::json::parse(out_.str())["status"], "match");
  cv::Mat black(150, 200, CV_8UC4, cv::Scalar(0, 0, 0, 255));
  save_png(path("mask.png"), black);
  write("m.json", R"({"mask": "mask.png"})");
  ASSERT_EQ(run({path("ref.png"), path("sub.png"), "--settings", path("m.json")}), 0) << err_.str();
  EXPECT_EQ(nlohmann::json::parse(out_.str())["status"], "identical");
}

TEST_F(Cli, MissingImageIsExitTwoNamingThePath) {
  EXPECT_EQ(run({path("ref.png"), path("nope.png")}), 2);
  EXPECT_NE(err_.str().find("nope.png"), std::string::npos);
  EXPECT_TRUE(out_.str().empty());
}

TEST_F(Cli, UnreadablePngIsExitTwo) {
  write("broken.png", "\x89PNG\r\n\x1a\n not really");
  EXPECT_EQ(run({path("ref.png"), path("broken.png")}), 2);
  EXPECT_NE(err_.str().find("broken.png"), std::string::npos);
}

TEST_F(Cli, BadSettingsAreExitTwoNamingTheKey) {
  write("bad.json", R"({"search_radius": -1})");
  EXPECT_EQ(run({path("ref.png"), path("sub.png"), "--settings", path("bad.json")}), 2);
  EXPECT_NE(err_.str().find("'search_radius'"), std::string::npos);
  EXPECT_EQ(run({path("ref.png"), path("sub.png"), "--settings", path("absent.json")}), 2);
  write("masked.json", R"({"mask": "absent-mask.png"})");
  EXPECT_EQ(run({path("ref.png"), path("sub.png"), "--settings", path("masked.json")}), 2);
}

TEST_F(Cli, UsageErrorsAreExitTwo) {
  EXPECT_EQ(run({path("ref.png")}), 2);
  EXPECT_EQ(run({path("ref.png"), path("sub.png"), "--frobnicate"}), 2);
  EXPECT_EQ(run({path("ref.png"), path("sub.png"), "--out"}), 2);
  EXPECT_EQ(run({"--help"}), 0);
  EXPECT_NE(out_.str().find("Usage"), std::string::npos);
}

TEST_F(Cli, CliMainTakesTheSubcommandAsArgvZero) {
  std::string a0 = "compare", a1 = path("ref.png"), a2 = path("ref.png");
  char* argv[] = {a0.data(), a1.data(), a2.data()};
  testing::internal::CaptureStdout();
  EXPECT_EQ(cli_main(3, argv), 0);
  EXPECT_NE(testing::internal::GetCapturedStdout().find("\"identical\""), std::string::npos);
}

}  // namespace
}  // namespace glgrade::compare
