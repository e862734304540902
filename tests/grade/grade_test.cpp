// grade(): verdicts of the runs, the runs criterion, not_run, sums, advice and pitfalls.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "harness/grade/grade.h"
#include "harness/grade/pitfalls.h"

namespace glgrade::grade {
namespace {
using nlohmann::json;
using testing::frame_with_rect;
using testing::RubricDir;
using testing::rubric_json;

const cv::Size kSize(120, 90);

class GradeTest : public ::testing::Test {
 protected:
  GradeTest()
      : rubric(dir.load("lab07/app1", rubric_json("lab07/app1", "first,second", R"([
          {"id": "runs", "kind": "runs", "points": 1, "title": {"ro": "Rulează", "en": "Runs"}},
          {"id": "looks", "kind": "image", "capture": "first", "points": 2,
           "title": {"ro": "Imaginea", "en": "The picture"},
           "feedback": {"ro": "Desenați pătratul.", "en": "Draw the square."},
           "pitfalls": ["depth_test"]},
          {"id": "moves", "kind": "behaviour", "check": "moved", "from": "first", "to": "second",
           "direction": "right", "min_px": 3, "points": 3,
           "title": {"ro": "Se mișcă", "en": "It moves"}},
          {"id": "depth", "kind": "trace", "at": "first", "points": 4,
           "title": {"ro": "Adâncime", "en": "Depth"},
           "require": [{"enabled": "GL_DEPTH_TEST"}]}])", 10))) {}

  static ScenarioRun scenario(json run, const cv::Mat& first, const cv::Mat& second) {
    ScenarioRun s;
    s.run = std::move(run);
    s.frames = {{"first", first}, {"second", second}};
    return s;
  }

  static json captures(bool depth_on) {
    json st = {{"enabled", depth_on ? json{"GL_DEPTH_TEST"} : json::array()},
               {"error", "GL_NO_ERROR"}};
    return {{{"name", "first"}, {"state", st}, {"trace", json::object()}},
            {{"name", "second"}, {"state", st}, {"trace", json::object()}}};
  }

  Runs reference() const {
    return {{scenario(testing::finished_run(captures(true)), frame_with_rect(kSize, {10, 10, 30, 30}),
                      frame_with_rect(kSize, {20, 10, 30, 30}))}};
  }

  RubricDir dir;
  Rubric rubric;
};

TEST_F(GradeTest, TheReferenceAgainstItselfGetsFullMarks) {
  const GradeResult g = grade(rubric, reference(), reference());
  EXPECT_EQ(g.verdict, "ok");
  EXPECT_EQ(g.score, 10);
  EXPECT_EQ(g.max_score, 10);
  for (const auto& c : g.criteria) EXPECT_EQ(c.status, Status::passed) << c.id;
  EXPECT_TRUE(g.notes.empty());
}

TEST_F(GradeTest, LostCriteriaCarryTheRubricsAdviceAndTheProvenPitfall) {
  json run = testing::finished_run(captures(false));
  run["trace"] = {{"clear_bits", {{"GL_COLOR_BUFFER_BIT", 2}}}};
  const Runs sub{{scenario(run, frame_with_rect(kSize, {10, 40, 30, 30}),
                           frame_with_rect(kSize, {10, 40, 30, 30}))}};
  const GradeResult g = grade(rubric, sub, reference());
  EXPECT_EQ(g.score, 1);
  const CriterionResult& looks = g.criteria[1];
  EXPECT_EQ(looks.status, Status::failed);
  EXPECT_NE(looks.feedback.en.find("Draw the square."), std::string::npos) << looks.feedback.en;
  EXPECT_NE(looks.feedback.en.find("GL_DEPTH_TEST is never enabled"), std::string::npos);
  EXPECT_NE(looks.feedback.en.find("the depth buffer is never cleared"), std::string::npos);
  EXPECT_NE(looks.feedback.ro.find("bufferul de adâncime nu este golit"), std::string::npos);
  EXPECT_EQ(g.criteria[2].status, Status::failed);  // did not move
  EXPECT_EQ(g.criteria[3].status, Status::failed);
}

TEST_F(GradeTest, ACompileErrorLosesTheRunsCriterionAndLeavesTheRestNotRun) {
  json run = {{"verdict", "compile_error"}, {"outcome", "not_run"}, {"captures", json::array()},
              {"compile", {{"ok", false}, {"diagnostics", "patrat.c:12: error: expected ';'"}}}};
  const Runs sub{{ScenarioRun{run, {}, {}}}};
  const GradeResult g = grade(rubric, sub, reference());
  EXPECT_EQ(g.verdict, "compile_error");
  EXPECT_EQ(g.score, 0);
  EXPECT_EQ(g.diagnostics, "patrat.c:12: error: expected ';'");
  EXPECT_EQ(g.criteria[0].status, Status::failed);
  EXPECT_EQ(g.criteria[0].feedback.en, "The program did not compile: see the compiler's messages.");
  for (std::size_t i = 1; i < g.criteria.size(); ++i) {
    EXPECT_EQ(g.criteria[i].status, Status::not_run);
    EXPECT_EQ(g.criteria[i].points, 0);
  }
}

TEST_F(GradeTest, ACrashIsExplainedWithItsSignal) {
  json run = {{"verdict", "runtime_error"}, {"outcome", "crashed"}, {"signal", "SIGSEGV"},
              {"captures", json::array()}};
  const GradeResult g = grade(rubric, Runs{{ScenarioRun{run, {}, {}}}}, reference());
  EXPECT_EQ(g.verdict, "runtime_error");
  EXPECT_NE(g.criteria[0].feedback.en.find("crashed (SIGSEGV)"), std::string::npos);
}

TEST_F(GradeTest, AProgramThatEndsBeforeTheScriptDoesNotFinish) {
  json run = testing::finished_run(captures(true));
  run["outcome"] = "exited";
  run["exit_code"] = 0;
  const GradeResult g = grade(rubric, Runs{{ScenarioRun{run, {}, {}}}}, reference());
  EXPECT_EQ(g.verdict, "did_not_finish");
  EXPECT_EQ(g.score, 0);
  EXPECT_NE(g.verdict_text.en.find("ended (exit code 0) before the end of the scenario"),
            std::string::npos);
}

TEST_F(GradeTest, TheGradersFaultIsNeverAScore) {
  json run = {{"verdict", "internal_error"}, {"outcome", "not_run"}, {"captures", json::array()},
              {"verdict_detail", "bwrap failed"}};
  const GradeResult g = grade(rubric, Runs{{ScenarioRun{run, {}, {}}}}, reference());
  EXPECT_EQ(g.verdict, "internal_error");
  // And runs that do not match the rubric's scenarios are the grader's fault too.
  EXPECT_EQ(grade(rubric, Runs{}, reference()).verdict, "internal_error");
}

TEST(PitfallTest, ColorMaterialIsProvenByTheTrace) {
  json run = testing::finished_run(
      json::array({{{"name", "a"}, {"state", {{"enabled", {"GL_LIGHTING", "GL_LIGHT0"}}}}}}),
      {{"calls", {{"glColor3f", 3}, {"auxSolidSphere", 1}}}});
  auto proven = proven_pitfalls({&run});
  ASSERT_EQ(proven.size(), 1u);
  EXPECT_EQ(proven[0].first, "color_material");
  EXPECT_NE(proven[0].second.en.find("enable GL_COLOR_MATERIAL"), std::string::npos);
  run["captures"][0]["state"]["enabled"].push_back("GL_COLOR_MATERIAL");
  EXPECT_TRUE(proven_pitfalls({&run}).empty());
}

TEST(PitfallTest, NormalsAndTextureSizes) {
  json run = testing::finished_run(
      json::array({{{"name", "a"},
                    {"state", {{"enabled", {"GL_LIGHTING"}},
                               {"texture", {{"binding_2d", 1}, {"width", 100}, {"height", 64}}}}}}}),
      {{"calls", {{"glVertex3f", 24}}}});
  auto proven = proven_pitfalls({&run});
  ASSERT_EQ(proven.size(), 2u);
  EXPECT_EQ(proven[0].first, "normals");
  EXPECT_EQ(proven[1].first, "texture_pow2");
  EXPECT_NE(proven[1].second.en.find("100×64"), std::string::npos);
}

TEST(PitfallTest, DepthTestIsNotBlamedWhenAllThreeStepsAreThere) {
  json run = testing::finished_run(
      json::array({{{"name", "a"}, {"state", {{"enabled", {"GL_DEPTH_TEST"}}}}}}),
      {{"clear_bits", {{"GL_DEPTH_BUFFER_BIT", 1}}}});
  run["window"]["display_mode"]["depth"] = true;
  EXPECT_FALSE(pitfall_feedback("depth_test", {&run}));
  run["window"]["display_mode"]["depth"] = false;
  auto t = pitfall_feedback("depth_test", {&run});
  ASSERT_TRUE(t);
  EXPECT_NE(t->en.find("AUX_DEPTH is missing"), std::string::npos);
  // What the trace cannot tell comes as the manual's rule.
  EXPECT_EQ(*pitfall_feedback("transform_order", {&run}), pitfall_rule("transform_order"));
}

}  // namespace
}  // namespace glgrade::grade
