// A grade hands each run of the submission the reference's frames of the same scenario as PNG
// files by their pixels (run::Options::known_pngs): a frame equal to one is linked, not encoded.
#include <gtest/gtest.h>

#include <filesystem>

#include "fixtures.h"
#include "harness/compare/image_io.h"
#include "harness/grade/pipeline.h"

namespace glgrade::grade {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

TEST(KnownPngsTest, ASubmissionsRunGetsTheReferencesFramesOfItsScenarioByTheirPixels) {
  testing::StandInGrade g;
  std::vector<const run::KnownPngs*> given;
  run::KnownPngs seen;
  g.env.run_program = [&](const run::Options& o) {
    given.push_back(o.known_pngs);
    if (o.known_pngs) seen = *o.known_pngs;
    fs::create_directories(o.out_dir);
    const cv::Mat frame = testing::frame_with_rect({40, 30}, {5, 5, 10, 10});
    compare::save_png(o.out_dir + "/initial.png", frame);
    return testing::finished_run(json::array({{{"name", "initial"},
                                               {"file", "initial.png"},
                                               {"width", 40},
                                               {"height", 30},
                                               {"sha256", "ab12"}}}));
  };
  g.grade();
  ASSERT_EQ(given.size(), 2u);
  EXPECT_EQ(given[0], nullptr) << "the reference's own run has nothing to link from";
  ASSERT_NE(given[1], nullptr);
  ASSERT_EQ(seen.size(), 1u);
  ASSERT_TRUE(seen.count(run::frame_key(40, 30, "ab12"))) << seen.begin()->first;
  const std::string from = seen.at(run::frame_key(40, 30, "ab12"));
  EXPECT_TRUE(fs::is_regular_file(from)) << from;
  EXPECT_EQ(fs::path(from).filename(), "initial.png");
  EXPECT_NE(from.find(g.env.cache_dir), std::string::npos) << "the cache's own file: " << from;
}

}  // namespace
}  // namespace glgrade::grade
