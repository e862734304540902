// A rubric is parsed once; every mistake names the file and the key path.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "harness/grade/rubric.h"

namespace glgrade::grade {
namespace {
using testing::RubricDir;
using testing::rubric_json;

const char* kRuns = R"({"id": "runs", "kind": "runs", "points": 1,
                        "title": {"ro": "Rulează", "en": "Runs"}})";

std::string error_of(const RubricDir& d, const std::string& id, const std::string& text) {
  try {
    d.load(id, text);
  } catch (const RubricError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(RubricTest, ParsesScenariosCriteriaAndVersion) {
  RubricDir d;
  const Rubric r = d.load("lab02/app1", rubric_json("lab02/app1", "initial,moved",
      std::string("[") + kRuns + R"(, {"id": "img", "kind": "image", "capture": "initial",
        "points": 2, "title": {"ro": "a", "en": "b"},
        "partial": {"metric": "iou", "points": [[0.95, 0.5], [0.5, 0]]}}])", 3));
  EXPECT_EQ(r.id, "lab02/app1");
  EXPECT_EQ(r.lab, 2);
  ASSERT_EQ(r.scenarios.size(), 1u);
  EXPECT_EQ(r.scenarios[0].captures, (std::vector<std::string>{"initial", "moved"}));
  ASSERT_EQ(r.criteria.size(), 2u);
  EXPECT_STREQ(r.criteria[1].kind(), "image");
  const auto& im = std::get<ImageSpec>(r.criteria[1].spec);
  ASSERT_TRUE(im.partial);
  EXPECT_EQ(im.partial->points.front().first, 0.5);  // sorted
  EXPECT_EQ(r.version.size(), 64u);
  EXPECT_EQ(r.scenario_of("moved"), 0);
  EXPECT_EQ(r.scenario_of("nope"), -1);
}

TEST(RubricTest, ACaptureNoScenarioTakesIsNamedWithItsKeyPath) {
  RubricDir d;
  const std::string crit = std::string("[") + kRuns + R"(,
      {"id": "first", "kind": "image", "capture": "initial", "points": 1,
       "title": {"ro": "a", "en": "b"}},
      {"id": "rot", "kind": "image", "capture": "rotated", "points": 1,
       "title": {"ro": "a", "en": "b"}}])";
  EXPECT_EQ(error_of(d, "lab07/app3", rubric_json("lab07/app3", "initial", crit, 3)),
            "lab07/app3.json: criteria[2].capture: no scenario captures \"rotated\"");
}

TEST(RubricTest, PointsThatDoNotAddUpAreRefused) {
  RubricDir d;
  EXPECT_EQ(error_of(d, "lab02/app1", rubric_json("lab02/app1", "initial", std::string("[") + kRuns + "]", 10)),
            "lab02/app1.json: criteria: the points add up to 1, the rubric's \"points\" says 10");
}

TEST(RubricTest, AnUnknownKeyIsATypoNotIgnored) {
  RubricDir d;
  const std::string e = error_of(d, "lab02/app1", rubric_json("lab02/app1", "initial",
      R"([{"id": "runs", "kind": "runs", "points": 1, "titel": {"ro": "a", "en": "b"}}])", 1));
  EXPECT_NE(e.find("lab02/app1.json: criteria[0]"), std::string::npos) << e;
}

TEST(RubricTest, FeedbackMustBeInBothLanguages) {
  RubricDir d;
  const std::string e = error_of(d, "lab02/app1", rubric_json("lab02/app1", "initial",
      R"([{"id": "runs", "kind": "runs", "points": 1, "title": {"ro": "Rulează"}}])", 1));
  EXPECT_EQ(e, "lab02/app1.json: criteria[0].title: missing \"en\"");
}

TEST(RubricTest, TheIdMustBeTheFilesPlace) {
  RubricDir d;
  const std::string e = error_of(d, "lab02/app2", rubric_json("lab02/app1", "initial",
      std::string("[") + kRuns + "]", 1));
  EXPECT_EQ(e, "lab02/app2.json: id: \"lab02/app1\" but the file says lab02/app2");
}

TEST(RubricTest, TwoScenariosMayNotTakeOneCaptureName) {
  RubricDir d;
  std::string text = rubric_json("lab02/app1", "initial", std::string("[") + kRuns + "]", 1);
  const std::string one = R"({"id": "main", "script": {"steps": [{"capture": "initial"}]}})";
  text.replace(text.find(one), one.size(),
               one + R"(, {"id": "other", "script": {"steps": [{"capture": "initial"}]}})");
  const std::string e = error_of(d, "lab02/app1", text);
  EXPECT_NE(e.find("scenarios[1]: capture \"initial\" is taken by two scenarios"), std::string::npos) << e;
}

TEST(RubricTest, ABadScriptIsReportedAtItsScenario) {
  RubricDir d;
  std::string text = rubric_json("lab02/app1", "initial", std::string("[") + kRuns + "]", 1);
  text.replace(text.find("{\"capture\": \"initial\"}"), 22, "{\"capture\": \"initial\"}, {\"key\": \"LEFTT\"}");
  const std::string e = error_of(d, "lab02/app1", text);
  EXPECT_EQ(e.rfind("lab02/app1.json: scenarios[0].script: ", 0), 0u) << e;
  EXPECT_NE(e.find("LEFTT"), std::string::npos) << e;
}

TEST(RubricTest, StateConditionsNeedACapture) {
  RubricDir d;
  const std::string e = error_of(d, "lab07/app1", rubric_json("lab07/app1", "initial",
      R"([{"id": "t", "kind": "trace", "points": 1, "title": {"ro": "a", "en": "b"},
           "require": [{"enabled": "GL_DEPTH_TEST"}]}])", 1));
  EXPECT_NE(e.find("criteria[0].require[0]: \"enabled\" reads the GL state at a capture"),
            std::string::npos) << e;
}

TEST(RubricTest, UnknownPitfallsAndBehavioursAreRefused) {
  RubricDir d;
  std::string e = error_of(d, "lab02/app1", rubric_json("lab02/app1", "initial",
      R"([{"id": "runs", "kind": "runs", "points": 1, "title": {"ro": "a", "en": "b"},
           "pitfalls": ["depth"]}])", 1));
  EXPECT_NE(e.find("criteria[0].pitfalls[0]: unknown pitfall \"depth\""), std::string::npos) << e;
  e = error_of(d, "lab02/app1", rubric_json("lab02/app1", "initial",
      R"([{"id": "b", "kind": "behaviour", "check": "jumped", "capture": "initial", "points": 1,
           "title": {"ro": "a", "en": "b"}}])", 1));
  EXPECT_NE(e.find("criteria[0].check: unknown check \"jumped\""), std::string::npos) << e;
}

TEST(RubricTest, CommentsAreAllowed) {
  RubricDir d;
  std::string text = "// a rubric\n" + rubric_json("lab02/app1", "initial", std::string("[") + kRuns + "]", 1);
  EXPECT_NO_THROW(d.load("lab02/app1", text));
}

TEST(RubricTest, VariantsMustNameExistingCriteria) {
  RubricDir d;
  std::string text = rubric_json("lab02/app1", "initial", std::string("[") + kRuns + "]", 1);
  text.insert(text.rfind('}'), R"(, "variants": [{"files": "../ref.c", "loses": ["moved"]}])");
  EXPECT_EQ(error_of(d, "lab02/app1", text),
            "lab02/app1.json: variants[0].loses[0]: no criterion \"moved\"");
}

TEST(RubricTest, FindRubricNeverLeavesTheFolder) {
  RubricDir d;
  d.write("lab02/app1", rubric_json("lab02/app1", "initial", std::string("[") + kRuns + "]", 1));
  EXPECT_TRUE(find_rubric(d.root(), "lab02/app1"));
  EXPECT_FALSE(find_rubric(d.root(), "lab02/app9"));
  EXPECT_FALSE(find_rubric(d.root() + "/lab02", "../lab02/app1"));
  EXPECT_FALSE(find_rubric(d.root(), "/etc/passwd"));
}

TEST(RubricTest, LoadAllSkipsGoldenFilesAndSortsById) {
  RubricDir d;
  d.write("lab03/app1", rubric_json("lab03/app1", "initial", std::string("[") + kRuns + "]", 1));
  d.write("lab02/app1", rubric_json("lab02/app1", "initial", std::string("[") + kRuns + "]", 1));
  d.write("lab02/app1.golden", R"({"assignment": "lab02/app1", "frames": {}})");
  const auto all = load_all(d.root());
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].id, "lab02/app1");
  EXPECT_EQ(all[1].id, "lab03/app1");
}

TEST(CreditCurveTest, PiecewiseLinearAndFlatBeyondItsEnds) {
  CreditCurve c{"iou", {{0.5, 0.0}, {0.9, 0.8}}};
  EXPECT_DOUBLE_EQ(c.at(0.1), 0.0);
  EXPECT_DOUBLE_EQ(c.at(0.7), 0.4);
  EXPECT_DOUBLE_EQ(c.at(0.99), 0.8);
}

}  // namespace
}  // namespace glgrade::grade
