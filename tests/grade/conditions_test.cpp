// Trace conditions read run.json: counts by a capture or by the end of the run, state at a
// capture, the window's mode; each on both sides of its bound.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "harness/grade/conditions.h"
#include "harness/grade/criteria.h"

namespace glgrade::grade {
namespace {
using nlohmann::json;
using testing::RubricDir;
using testing::rubric_json;

class ConditionsTest : public ::testing::Test {
 protected:
  ConditionsTest()
      : rubric(dir.load("lab07/app1", rubric_json("lab07/app1", "first,rotated",
                                                  R"([{"id": "runs", "kind": "runs", "points": 1,
                                                      "title": {"ro": "a", "en": "b"}}])", 1))) {
    json state_first = {{"enabled", {"GL_DEPTH_TEST"}},
                        {"error", "GL_NO_ERROR"},
                        {"depth", {{"func", "GL_LESS"}}},
                        {"current_color", {1.0, 0.5, 0.0, 1.0}}};
    json state_rot = {{"enabled", {"GL_DEPTH_TEST", "GL_CULL_FACE"}},
                      {"error", "GL_INVALID_OPERATION"},
                      {"depth", {{"func", "GL_GREATER"}}},
                      {"current_color", {1.0, 0.5, 0.0, 1.0}}};
    json caps = {{{"name", "first"}, {"state", state_first},
                  {"trace", {{"calls", {{"gluCylinder", 1}}}, {"begin_modes", json::object()}}}},
                 {{"name", "rotated"}, {"state", state_rot},
                  {"trace", {{"calls", {{"gluCylinder", 3}, {"auxSolidSphere", 1}}},
                             {"begin_modes", {{"GL_QUADS", 2}}}}}}};
    run = testing::finished_run(
        caps, {{"calls", {{"gluCylinder", 4}, {"auxSolidSphere", 1}, {"glClear", 5}}},
               {"begin_modes", {{"GL_QUADS", 3}}},
               {"clear_bits", {{"GL_COLOR_BUFFER_BIT", 5}}},
               {"nodes", {{"Cylinder", 12}, {"Sphere", 8}}},
               {"indexed_face_sets",
                {{{"faces", 5}, {"face_sizes", {3, 4, 3, 3, 3}}}}}});
    run["window"]["display_mode"]["depth"] = true;
    view = TraceView{{&run}, &rubric};
  }

  ConditionResult eval(const std::string& cond_json, const std::string& at = "") {
    const json j = json::parse(cond_json);
    return evaluate(parse_condition(Node(j, "t.json", "c"), at), view);
  }

  RubricDir dir;
  Rubric rubric;
  json run;
  TraceView view;
};

TEST_F(ConditionsTest, CalledCountsByTheEndOfTheRunOrByACapture) {
  EXPECT_TRUE(eval(R"({"called": "gluCylinder", "min": 4})").holds);
  EXPECT_FALSE(eval(R"({"called": "gluCylinder", "min": 5})").holds);
  EXPECT_TRUE(eval(R"({"called": "gluCylinder", "max": 1, "at": "first"})").holds);
  EXPECT_FALSE(eval(R"({"called": "gluCylinder", "max": 2, "at": "rotated"})").holds);
  const ConditionResult never = eval(R"({"called": "gluSphere"})");
  EXPECT_FALSE(never.holds);
  EXPECT_EQ(never.observed.en, "`gluSphere` is never called");
}

TEST_F(ConditionsTest, CalledWithSeveralNamesSumsThem) {
  EXPECT_TRUE(eval(R"({"called": ["gluSphere", "auxSolidSphere"]})").holds);
  EXPECT_FALSE(eval(R"({"called": ["gluSphere", "gluDisk"]})").holds);
}

TEST_F(ConditionsTest, BeginModesAndClearBits) {
  EXPECT_TRUE(eval(R"({"begin_mode": "GL_QUADS", "min": 3})").holds);
  EXPECT_FALSE(eval(R"({"begin_mode": "GL_QUAD_STRIP"})").holds);
  EXPECT_TRUE(eval(R"({"cleared": "GL_COLOR_BUFFER_BIT"})").holds);
  const ConditionResult depth = eval(R"({"cleared": ["GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT"]})");
  EXPECT_FALSE(depth.holds);
  EXPECT_EQ(depth.observed.en, "`glClear` never clears `GL_DEPTH_BUFFER_BIT`");
}

TEST_F(ConditionsTest, EnabledAndDisabledAtACapture) {
  EXPECT_TRUE(eval(R"({"enabled": "GL_DEPTH_TEST", "at": "first"})").holds);
  EXPECT_FALSE(eval(R"({"enabled": ["GL_DEPTH_TEST", "GL_CULL_FACE"], "at": "first"})").holds);
  EXPECT_TRUE(eval(R"({"enabled": ["GL_DEPTH_TEST", "GL_CULL_FACE"], "at": "rotated"})").holds);
  EXPECT_TRUE(eval(R"({"disabled": "GL_CULL_FACE"})", "first").holds);
  EXPECT_FALSE(eval(R"({"disabled": "GL_CULL_FACE"})", "rotated").holds);
}

TEST_F(ConditionsTest, StateValuesWithOneOfAndTolerance) {
  EXPECT_TRUE(eval(R"({"state": "depth.func", "equals": "GL_GREATER", "at": "rotated"})").holds);
  const ConditionResult less = eval(R"({"state": "depth.func", "equals": "GL_GREATER", "at": "first"})");
  EXPECT_FALSE(less.holds);
  EXPECT_EQ(less.observed.en, "`depth.func` at capture `first` is `GL_LESS`, expected `GL_GREATER`");
  EXPECT_TRUE(eval(R"({"state": "depth.func", "one_of": ["GL_LESS", "GL_LEQUAL"], "at": "first"})").holds);
  EXPECT_TRUE(eval(R"({"state": "current_color", "equals": [1, 0.52, 0, 1], "tolerance": 0.03, "at": "first"})").holds);
  EXPECT_FALSE(eval(R"({"state": "current_color", "equals": [1, 0.52, 0, 1], "tolerance": 0.01, "at": "first"})").holds);
}

TEST_F(ConditionsTest, AMissedToleranceIsSaidWithTheExpectedValue) {
  const ConditionResult far =
      eval(R"({"state": "current_color.1", "equals": 0.2, "tolerance": 0.25, "at": "first"})");
  EXPECT_FALSE(far.holds);
  EXPECT_EQ(far.observed.en, "`current_color.1` at capture `first` is `0.5`, expected `0.2` ± 0.25");
  EXPECT_EQ(far.observed.ro, "`current_color.1` la captura `first` este `0.5`, se așteaptă `0.2` ± 0,25");
  EXPECT_TRUE(
      eval(R"({"state": "current_color.1", "equals": 0.2, "tolerance": 0.3, "at": "first"})").holds);
}

TEST_F(ConditionsTest, ANumberInAStatePathIndexesAnArray) {
  EXPECT_TRUE(eval(R"({"state": "current_color.1", "equals": 0.5, "at": "first"})").holds);
  EXPECT_FALSE(eval(R"({"state": "current_color.1", "equals": 1.0, "at": "first"})").holds);
  const ConditionResult w = eval(R"({"state": "current_color.3", "equals": 1, "at": "rotated"})");
  EXPECT_TRUE(w.holds) << w.observed.en;
  EXPECT_EQ(w.figure, 1.0);
}

TEST_F(ConditionsTest, AnIndexPastTheEndOrIntoAnObjectCannotBeRead) {
  const ConditionResult past = eval(R"({"state": "current_color.4", "equals": 1, "at": "first"})");
  EXPECT_FALSE(past.holds);
  EXPECT_NE(past.observed.en.find("could not be read"), std::string::npos) << past.observed.en;
  EXPECT_FALSE(eval(R"({"state": "depth.0", "equals": "GL_LESS", "at": "first"})").holds);
}

TEST_F(ConditionsTest, AStateThatDoesNotHoldSaysHowItReadsWhenForbidden) {
  const ConditionResult r =
      eval(R"({"state": "depth.func", "equals": "GL_GREATER", "at": "first"})");
  EXPECT_FALSE(r.holds);
  EXPECT_NE(r.forbidden_ok.en.find("is `GL_LESS`, not `GL_GREATER`"), std::string::npos)
      << r.forbidden_ok.en;
  EXPECT_TRUE(
      eval(R"({"state": "depth.func", "equals": "GL_LESS", "at": "first"})").forbidden_ok.empty());
}

TEST_F(ConditionsTest, AForbiddenStateThatDoesNotHoldPassesWithoutSayingExpected) {
  const json forbid = json::parse(R"({"state": "depth.func", "equals": "GL_GREATER"})");
  TraceSpec spec;
  spec.forbid.push_back(parse_condition(Node(forbid, "t.json", "forbid[0]"), "first"));
  CriterionResult passed;
  passed.max_points = 1;
  grade_trace(spec, view, passed);
  EXPECT_EQ(passed.status, Status::passed);
  EXPECT_EQ(passed.feedback.en.find("expected"), std::string::npos) << passed.feedback.en;
  EXPECT_NE(passed.feedback.en.find("not `GL_GREATER`"), std::string::npos) << passed.feedback.en;

  TraceSpec held;
  held.forbid.push_back(parse_condition(Node(forbid, "t.json", "forbid[0]"), "rotated"));
  CriterionResult lost;
  lost.max_points = 1;
  grade_trace(held, view, lost);
  EXPECT_EQ(lost.status, Status::failed);
  EXPECT_NE(lost.feedback.en.find("Not allowed here"), std::string::npos) << lost.feedback.en;
}

TEST_F(ConditionsTest, WindowModeAndGlErrors) {
  EXPECT_TRUE(eval(R"({"window": "depth", "equals": true})").holds);
  EXPECT_FALSE(eval(R"({"window": "double", "equals": true})").holds);
  EXPECT_TRUE(eval(R"({"no_gl_error": true, "at": "first"})").holds);
  EXPECT_FALSE(eval(R"({"no_gl_error": true, "at": "rotated"})").holds);
}

TEST_F(ConditionsTest, Combinations) {
  EXPECT_TRUE(eval(R"({"any_of": [{"called": "gluSphere"}, {"called": "auxSolidSphere"}]})").holds);
  EXPECT_FALSE(eval(R"({"all_of": [{"called": "gluSphere"}, {"called": "auxSolidSphere"}]})").holds);
  EXPECT_TRUE(eval(R"({"none_of": [{"called": "gluSphere"}, {"called": "gluDisk"}]})").holds);
  EXPECT_FALSE(eval(R"({"none_of": [{"called": "gluSphere"}, {"called": "auxSolidSphere"}]})").holds);
}

TEST_F(ConditionsTest, VrmlNodesAndFaceSets) {
  EXPECT_TRUE(eval(R"({"nodes": "Cylinder", "min": 12, "max": 12})").holds);
  EXPECT_FALSE(eval(R"({"nodes": "Cylinder", "min": 13})").holds);
  EXPECT_TRUE(eval(R"({"face_set": {"faces": 5, "face_sizes": [4, 3, 3, 3, 3]}})").holds);
  EXPECT_FALSE(eval(R"({"face_set": {"face_sizes": [3, 3, 4, 4, 4]}})").holds);
  EXPECT_FALSE(eval(R"({"face_set": {"faces": 6}})").holds);
}

TEST_F(ConditionsTest, BadConditionsAreRefusedWithTheirPath) {
  auto error = [](const std::string& text) -> std::string {
    const json j = json::parse(text);
    try {
      parse_condition(Node(j, "t.json", "require[0]"), "");
    } catch (const RubricError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  EXPECT_EQ(error(R"({"called": "glutSolidSphere"})"),
            "t.json: require[0].called: \"glutSolidSphere\" is not a GL, GLU or aux function name");
  EXPECT_EQ(error(R"({"begin_mode": "GL_QUAD"})"),
            "t.json: require[0].begin_mode: \"GL_QUAD\" is not a glBegin mode");
  EXPECT_EQ(error(R"({"state": "depthh.func", "equals": 1, "at": "x"})"),
            "t.json: require[0].state: \"depthh.func\": the state snapshot has no \"depthh\" (docs/rubrics.md)");
  EXPECT_EQ(error(R"({"called": "glBegin", "begin_mode": "GL_QUADS"})"),
            "t.json: require[0]: one condition per object: both \"begin_mode\" and \"called\"");
  EXPECT_EQ(error(R"({"called": "glBegin", "min": 3, "max": 2})"), "t.json: require[0]: max is below min");
}

}  // namespace
}  // namespace glgrade::grade
