// grade.json, feedback.md and Gradescope's results.json: the fields the service and students
// read, both languages, and a student's text shown as text.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures.h"
#include "harness/grade/output.h"

namespace glgrade::grade {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using testing::RubricDir;
using testing::rubric_json;

GradeResult sample() {
  GradeResult g;
  g.assignment = "lab02/app1";
  g.rubric_version = std::string(64, 'a');
  g.score = 4.5;
  g.max_score = 10;
  g.verdict = "ok";
  CriterionResult a;
  a.id = "initial";
  a.kind = "image";
  a.title = {"Pătratul", "The square"};
  a.points = 1.5;
  a.max_points = 2;
  a.status = Status::partial;
  a.feedback = {"Deplasat <script>alert(1)</script>", "Shifted <script>alert(1)</script>"};
  a.figures = {{"iou", 0.8}};
  a.evidence.push_back({"diff", cv::Mat(4, 4, CV_8UC4, cv::Scalar(1, 2, 3, 255)), ""});
  g.criteria.push_back(a);
  CriterionResult b = a;
  b.id = "moves";
  b.kind = "behaviour";
  b.status = Status::passed;
  b.points = b.max_points = 3;
  b.evidence.clear();
  g.criteria.push_back(b);
  g.notes.push_back({"normals", {"Fără normale", "No normals"}});
  g.diagnostics = "a.c:1: error: ```` oops";
  return g;
}

class OutputTest : public ::testing::Test {
 protected:
  OutputTest() : rubric(dir.load("lab02/app1", rubric_json("lab02/app1", "initial", R"([
      {"id": "runs", "kind": "runs", "points": 1, "title": {"ro": "a", "en": "b"}}])", 1))) {}
  RubricDir dir;
  Rubric rubric;
};

TEST_F(OutputTest, GradeJsonHasTheFieldsTheServiceReadsInBothLanguages) {
  const auto j = to_json(sample(), rubric, Lang::en);
  for (const char* k : {"assignment", "score", "max_score", "verdict", "criteria", "notes",
                        "diagnostics", "rubric_version", "i18n"})
    EXPECT_TRUE(j.contains(k)) << k;
  const auto& c = j["criteria"][0];
  for (const char* k : {"id", "title", "points", "max_points", "status", "feedback", "evidence",
                        "figures"})
    EXPECT_TRUE(c.contains(k)) << k;
  EXPECT_EQ(c["status"], "partial");
  EXPECT_EQ(c["title"], "The square");
  EXPECT_EQ(c["i18n"]["title"]["ro"], "Pătratul");
  EXPECT_EQ(c["evidence"][0]["file"], "evidence/initial-diff.png");
}

TEST_F(OutputTest, WriteGradeWritesEveryNamedEvidenceFile) {
  const std::string out = dir.root() + "/out";
  const auto j = write_grade(out, sample(), rubric, Lang::ro);
  EXPECT_TRUE(fs::is_regular_file(out + "/grade.json"));
  EXPECT_TRUE(fs::is_regular_file(out + "/feedback.md"));
  for (const auto& c : j["criteria"])
    for (const auto& e : c["evidence"])
      EXPECT_TRUE(fs::is_regular_file(out + "/" + e["file"].get<std::string>())) << e.dump();
}

TEST_F(OutputTest, FeedbackShowsAStudentsTextAsTextInTheChosenLanguage) {
  const json j = json(to_json(sample(), rubric, Lang::en));
  const std::string ro = feedback_markdown(j, Lang::ro), en = feedback_markdown(j, Lang::en);
  EXPECT_NE(ro.find("Punctaj: 4,5 / 10"), std::string::npos) << ro;
  EXPECT_NE(en.find("Score: 4.5 / 10"), std::string::npos) << en;
  EXPECT_NE(ro.find("Pătratul"), std::string::npos);
  EXPECT_EQ(en.find("<script>"), std::string::npos) << en;
  EXPECT_NE(en.find("&lt;script&gt;"), std::string::npos);
  EXPECT_NE(en.find("No normals"), std::string::npos);
  // The compiler's text sits in a fence longer than any run of backticks inside it.
  EXPECT_NE(en.find("`````\na.c:1: error: ```` oops\n`````"), std::string::npos) << en;
}

TEST_F(OutputTest, GradescopeResultsFollowTheAutograderSchema) {
  const auto r = gradescope_results(json(to_json(sample(), rubric, Lang::en)), Lang::en);
  EXPECT_DOUBLE_EQ(r["score"].get<double>(), 4.5);
  ASSERT_EQ(r["tests"].size(), 2u);
  for (const auto& t : r["tests"]) {
    for (const char* k : {"name", "score", "max_score", "output", "visibility"})
      EXPECT_TRUE(t.contains(k)) << k;
    EXPECT_TRUE(t["score"].is_number());
    EXPECT_TRUE(t["max_score"].is_number());
    EXPECT_TRUE(t["visibility"] == "visible");
  }
  EXPECT_EQ(r["tests"][0]["status"], "failed");
  EXPECT_EQ(r["tests"][1]["status"], "passed");
}

}  // namespace
}  // namespace glgrade::grade
