// A submission's CPU limit per scenario comes from its reference's (grade/pipeline.h): ten times
// what the reference used, never under 2 s nor over the environment's limit.
#include <gtest/gtest.h>

#include <filesystem>

#include "fixtures.h"
#include "harness/grade/pipeline.h"

namespace glgrade::grade {
namespace {
namespace fs = std::filesystem;

TEST(ScenarioCpuLimit, TenTimesTheReferenceBetweenTheFloorAndTheCeiling) {
  EXPECT_DOUBLE_EQ(scenario_cpu_limit(0.30, 5), 3.0);
  EXPECT_DOUBLE_EQ(scenario_cpu_limit(0.19, 5), 2.0);   // under the floor
  EXPECT_DOUBLE_EQ(scenario_cpu_limit(0.21, 5), 2.1);   // just over it
  EXPECT_DOUBLE_EQ(scenario_cpu_limit(0.49, 5), 4.9);
  EXPECT_DOUBLE_EQ(scenario_cpu_limit(0.51, 5), 5.0);   // the ceiling
  EXPECT_DOUBLE_EQ(scenario_cpu_limit(0.30, 1.5), 1.5);  // a tighter environment wins
  EXPECT_DOUBLE_EQ(scenario_cpu_limit(0, 5), 5.0);       // not measured
}

TEST(ScenarioCpuLimit, EachScenarioOfASubmissionGetsItsReferencesLimit) {
  testing::StandInGrade g;
  std::vector<double> limits;
  g.env.run_program = [&](const run::Options& o) {
    limits.push_back(o.limits.run.cpu_seconds);
    fs::create_directories(o.out_dir);
    nlohmann::json j = testing::finished_run();
    j["run"] = {{"cpu_seconds", 0.35}};  // what the reference, the first run, reports
    return j;
  };
  g.grade();
  ASSERT_EQ(limits.size(), 2u);
  EXPECT_DOUBLE_EQ(limits[0], g.env.limits.run.cpu_seconds) << "the reference: the ceiling";
  EXPECT_DOUBLE_EQ(limits[1], 3.5) << "the submission: ten times the reference";
}

}  // namespace
}  // namespace glgrade::grade
