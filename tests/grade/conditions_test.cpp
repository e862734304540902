// Trace conditions read the GL state a capture recorded in run.json (harness/grade/conditions.h).
#include "harness/grade/conditions.h"

#include <gtest/gtest.h>

#include "harness/grade/criteria.h"
#include "harness/grade/rubric.h"

namespace glgrade::grade {
namespace {

using nlohmann::json;

// One scenario taking the captures `names`; the n-th one (from 1) has a diffuse red of n/4.
struct Fixture {
  Rubric rubric;
  json run;
  explicit Fixture(const std::vector<std::string>& names) {
    Scenario s;
    s.id = "keys";
    s.captures = names;
    rubric.scenarios.push_back(s);
    run = {{"captures", json::array()}};
    double red = 0.0;
    for (const std::string& n : names) {
      red += 0.25;
      run["captures"].push_back({{"name", n},
                                 {"state",
                                  {{"material", {{"front", {{"diffuse", {red, 0.2, 0.3, 1.0}}}}}},
                                   {"enabled", {"GL_LIGHTING", "GL_LIGHT0"}}}}});
    }
  }
  ConditionResult eval(const json& condition) const {
    const Node n(condition, "test.json", "condition");
    const Condition c = parse_condition(n, "");
    return evaluate(c, TraceView{{&run}, &rubric});
  }
};

TEST(TraceCondition, StateIsReadAtTheNamedCapture) {
  const Fixture f({"first", "second", "third"});
  const ConditionResult r = f.eval({{"state", "material.front.diffuse"},
                                    {"equals", {0.5, 0.2, 0.3, 1.0}},
                                    {"tolerance", 1e-6},
                                    {"at", "second"}});
  EXPECT_TRUE(r.holds) << r.observed.en;
  EXPECT_EQ(r.figure, (json{0.5, 0.2, 0.3, 1.0}));
}

TEST(TraceCondition, StateOfAnotherCaptureDoesNotHold) {
  const Fixture f({"first", "second", "third"});
  const ConditionResult r = f.eval(
      {{"state", "material.front.diffuse"}, {"equals", {0.5, 0.2, 0.3, 1.0}}, {"at", "third"}});
  EXPECT_FALSE(r.holds);
  EXPECT_EQ(r.figure, (json{0.75, 0.2, 0.3, 1.0}));
}

TEST(TraceCondition, EnabledIsReadAtTheNamedCapture) {
  const Fixture f({"first", "second"});
  EXPECT_TRUE(f.eval({{"enabled", "GL_LIGHT0"}, {"at", "second"}}).holds);
  EXPECT_FALSE(f.eval({{"enabled", "GL_DEPTH_TEST"}, {"at", "second"}}).holds);
}

TEST(TraceCondition, NumberInAStatePathIndexesAnArray) {
  const Fixture f({"first", "second"});
  EXPECT_TRUE(
      f.eval({{"state", "material.front.diffuse.0"}, {"equals", 0.5}, {"at", "second"}}).holds);
  EXPECT_FALSE(
      f.eval({{"state", "material.front.diffuse.0"}, {"equals", 0.25}, {"at", "second"}}).holds);
  const ConditionResult w =
      f.eval({{"state", "material.front.diffuse.3"}, {"equals", 1.0}, {"at", "first"}});
  EXPECT_TRUE(w.holds) << w.observed.en;
  EXPECT_EQ(w.figure, 1.0);
}

TEST(TraceCondition, IndexPastTheEndOfAnArrayCannotBeRead) {
  const Fixture f({"first"});
  const ConditionResult r =
      f.eval({{"state", "material.front.diffuse.4"}, {"equals", 1.0}, {"at", "first"}});
  EXPECT_FALSE(r.holds);
  EXPECT_NE(r.observed.en.find("could not be read"), std::string::npos) << r.observed.en;
  EXPECT_FALSE(f.eval({{"state", "material.front.0"}, {"equals", 1.0}, {"at", "first"}}).holds);
}

TEST(TraceCriterion, ForbiddenStateThatDoesNotHoldReadsAsNotThatValue) {
  const Fixture f({"first"});
  const json forbid = {{"state", "material.front.diffuse"}, {"equals", {0.8, 0.8, 0.8, 1.0}}};
  TraceSpec spec;
  spec.forbid.push_back(parse_condition(Node(forbid, "test.json", "forbid[0]"), "first"));
  CriterionResult out;
  out.max_points = 1;
  grade_trace(spec, TraceView{{&f.run}, &f.rubric}, out);
  EXPECT_EQ(out.status, Status::passed);
  EXPECT_EQ(out.feedback.en.find("expected"), std::string::npos) << out.feedback.en;
  EXPECT_NE(out.feedback.en.find("not `[0.8,0.8,0.8,1.0]`"), std::string::npos) << out.feedback.en;
}

TEST(TraceCriterion, ForbiddenStateThatHoldsIsLost) {
  const Fixture f({"first"});
  const json forbid = {{"state", "material.front.diffuse"}, {"equals", {0.25, 0.2, 0.3, 1.0}}};
  TraceSpec spec;
  spec.forbid.push_back(parse_condition(Node(forbid, "test.json", "forbid[0]"), "first"));
  CriterionResult out;
  out.max_points = 1;
  grade_trace(spec, TraceView{{&f.run}, &f.rubric}, out);
  EXPECT_EQ(out.status, Status::failed);
  EXPECT_NE(out.feedback.en.find("Not allowed here"), std::string::npos) << out.feedback.en;
}

}  // namespace
}  // namespace glgrade::grade
