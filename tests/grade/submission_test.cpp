// What a student hands in is checked against the assignment before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fixtures.h"
#include "harness/grade/pipeline.h"

namespace glgrade::grade {
namespace {
using testing::RubricDir;
using testing::rubric_json;

class SubmissionTest : public ::testing::Test {
 protected:
  SubmissionTest()
      : c_lab(dir.load("lab02/app1", rubric_json("lab02/app1", "initial", kRuns, 1))) {
    std::string v = rubric_json("lab01/app2", "initial", kRuns, 1);
    v.insert(v.rfind('}'), R"(, "kind": "vrml")");
    vrml_lab = dir.load("lab01/app2", v);
  }
  static constexpr const char* kRuns =
      R"([{"id": "runs", "kind": "runs", "points": 1, "title": {"ro": "a", "en": "b"}}])";

  std::string error(const Rubric& r, std::vector<std::string> files) {
    try {
      check_submission(r, files);
    } catch (const run::InputError& e) {
      return e.what();
    }
    return "(accepted)";
  }

  RubricDir dir;
  Rubric c_lab, vrml_lab;
};

TEST_F(SubmissionTest, SourcesHeadersAndImagesAreAccepted) {
  EXPECT_EQ(error(c_lab, {"patrat.c"}), "(accepted)");
  EXPECT_EQ(error(c_lab, {"Tema1.CPP", "util.h", "covor.bmp"}), "(accepted)");
}

TEST_F(SubmissionTest, NoFilesOrNoSourceSaysWhatToHandIn) {
  EXPECT_EQ(error(c_lab, {}).rfind("no files given: hand in the program's source", 0), 0u);
  EXPECT_EQ(error(c_lab, {"util.h"}),
            "no C or C++ source among the files (.c, .cpp): hand in the program");
}

TEST_F(SubmissionTest, ACompiledProgramIsRefused) {
  EXPECT_EQ(error(c_lab, {"patrat.c", "patrat.exe"}).rfind("patrat.exe: a compiled file", 0), 0u);
  EXPECT_EQ(error(c_lab, {"patrat.OBJ"}).rfind("patrat.OBJ: a compiled file", 0), 0u);
}

TEST_F(SubmissionTest, TheOtherKindOfLabIsRefused) {
  EXPECT_EQ(error(c_lab, {"cub.wrl"}),
            "cub.wrl: a VRML scene, but lab02/app1 is a C program: hand in the .c or .cpp file");
  EXPECT_EQ(error(vrml_lab, {"piramida.c"}),
            "piramida.c: lab01/app2 is a VRML assignment: hand in one .wrl scene");
  EXPECT_EQ(error(vrml_lab, {"a.wrl", "b.wrl"}), "more than one .wrl scene: hand in one");
  EXPECT_EQ(error(vrml_lab, {"piramida.wrl"}), "(accepted)");
}

TEST_F(SubmissionTest, UnknownKindsAndTooManyFilesAreRefused) {
  EXPECT_EQ(error(c_lab, {"patrat.c", "proiect.dsw"}).rfind("proiect.dsw: not a file of this assignment", 0), 0u);
  std::vector<std::string> many(21, "a.c");
  EXPECT_EQ(error(c_lab, many), "21 files: lab02/app1 takes at most 20");
}

}  // namespace
}  // namespace glgrade::grade
