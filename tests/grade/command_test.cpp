// The grading commands as a user runs them: real programs, the sandbox, the files written, the
// exit status (0 graded, 2 bad input, 3 the grader's fault) and the messages.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

class GradeCommandTest : public ::testing::Test {
 protected:
  GradeCommandTest() {
    std::string templ = (fs::temp_directory_path() / "grade-cmd-XXXXXX").string();
    tmp = ::mkdtemp(templ.data());
  }
  ~GradeCommandTest() override {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  }

  // Runs glgrade with `args` (a shell word list), without the pool daemon, with its own cache.
  Result glgrade(const std::string& args) {
    const std::string cmd = "cd " + std::string(SOURCE_DIR) + " && GLGRADE_POOL=off " GLGRADE_BIN
                            " " + args + " --cache " + tmp + "/cache 2>&1";
    Result r;
    FILE* p = ::popen(cmd.c_str(), "r");
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
  }

  std::string write(const std::string& name, const std::string& text) {
    const std::string p = tmp + "/" + name;
    fs::create_directories(fs::path(p).parent_path());
    std::ofstream(p) << text;
    return p;
  }

  static json read_json(const std::string& path) {
    std::ifstream in(path);
    return json::parse(in);
  }

  std::string tmp;
};

// A program of lab 2's template whose display is replaced by `display_body`.
std::string patrat_with(const std::string& display_body) {
  return "#include \"glos.h\"\n#include <GL/gl.h>\n#include <GL/glu.h>\n#include <GL/glaux.h>\n"
         "void CALLBACK display(void) {\n" + display_body + "\n}\n"
         "int main(int argc, char** argv) {\n"
         "  auxInitDisplayMode(AUX_SINGLE | AUX_RGB);\n  auxInitPosition(0, 0, 300, 200);\n"
         "  auxInitWindow(\"x\");\n  auxMainLoop(display);\n  return 0;\n}\n";
}

TEST_F(GradeCommandTest, TheReferenceSolutionGetsFullMarksWithEvidenceAndGradescopeResults) {
  const Result r = glgrade("grade -a lab02/app1 reference_labs/lab02/app1_patrat.c --out " + tmp +
                           "/g --lang en --format gradescope");
  ASSERT_EQ(r.status, 0) << r.output;
  const json g = read_json(tmp + "/g/grade.json");
  EXPECT_EQ(g["assignment"], "lab02/app1");
  EXPECT_EQ(g["verdict"], "ok");
  EXPECT_EQ(g["score"], g["max_score"]) << g.dump(1);
  for (const json& c : g["criteria"]) {
    EXPECT_EQ(c["status"], "passed") << c.dump();
    for (const json& e : c["evidence"])
      EXPECT_TRUE(fs::is_regular_file(tmp + "/g/" + e["file"].get<std::string>())) << e;
  }
  // Its frame is the reference's own: the two frames, and no difference picture of nothing.
  EXPECT_TRUE(fs::is_regular_file(tmp + "/g/evidence/initial-reference.png"));
  EXPECT_TRUE(fs::is_regular_file(tmp + "/g/evidence/initial-submission.png"));
  EXPECT_FALSE(fs::exists(tmp + "/g/evidence/initial-strip.png"));
  EXPECT_TRUE(fs::is_regular_file(tmp + "/g/feedback.md"));
  const json gs = read_json(tmp + "/g/results.json");
  EXPECT_EQ(gs["score"], g["score"]);
  EXPECT_EQ(gs["tests"].size(), g["criteria"].size());
}

TEST_F(GradeCommandTest, ABuggyVariantLosesItsCriteriaWithFeedbackInRomanian) {
  const Result r = glgrade(
      "grade -a lab02/app1 reference_labs/lab02/variants/app1/bug_up_down_swapped.c --out " + tmp +
      "/g --lang ro");
  ASSERT_EQ(r.status, 0) << r.output;
  const json g = read_json(tmp + "/g/grade.json");
  EXPECT_LT(g["score"].get<double>(), g["max_score"].get<double>());
  std::ifstream md(tmp + "/g/feedback.md");
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_NE(ss.str().find("După apăsarea tastei UP de 3 ori"), std::string::npos) << ss.str();
  EXPECT_NE(ss.str().find("px în jos (se așteaptă în sus"), std::string::npos) << ss.str();
}

TEST_F(GradeCommandTest, AnUnknownAssignmentIsBadInput) {
  const Result r = glgrade("grade -a lab02/app99 reference_labs/lab02/app1_patrat.c --out " + tmp + "/g");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("unknown assignment \"lab02/app99\""), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp + "/g"));
}

TEST_F(GradeCommandTest, NoFilesIsBadInput) {
  const Result r = glgrade("grade -a lab02/app1 --out " + tmp + "/g");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("files"), std::string::npos) << r.output;
}

TEST_F(GradeCommandTest, ACompiledProgramIsRefusedBeforeAnythingRuns) {
  const std::string exe = write("patrat.exe", "MZ\x90");
  const Result r = glgrade("grade -a lab02/app1 " + exe + " --out " + tmp + "/g");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("patrat.exe: a compiled file; hand in the source"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(tmp + "/g"));
}

TEST_F(GradeCommandTest, ABrokenRubricIsBadInputNamingTheFileAndKeyPath) {
  std::ifstream in(std::string(SOURCE_DIR) + "/rubrics/lab02/app1.json");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  text.replace(text.find("\"capture\": \"initial\", \"points\": 2"), 21, "\"capture\": \"initail\",");
  // The copy points at the course's reference through an absolute path.
  const std::string ref = std::string(SOURCE_DIR) + "/reference_labs/";
  for (std::size_t p; (p = text.find("../../reference_labs/")) != std::string::npos;)
    text.replace(p, 21, ref);
  write("rubrics/lab02/app1.json", text);
  const Result r = glgrade("grade --rubrics " + tmp + "/rubrics -a lab02/app1 "
                           "reference_labs/lab02/app1_patrat.c --out " + tmp + "/g");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("lab02/app1.json: criteria[1].capture: no scenario captures \"initail\""),
            std::string::npos)
      << r.output;
}

TEST_F(GradeCommandTest, ACrashingProgramGetsAGradeThatExplainsTheCrash) {
  const std::string src = write("crash/patrat.c", patrat_with("int *p = 0; *p = 1;"));
  const Result r = glgrade("grade -a lab02/app1 " + src + " --out " + tmp + "/g --lang en");
  ASSERT_EQ(r.status, 0) << r.output;
  const json g = read_json(tmp + "/g/grade.json");
  EXPECT_EQ(g["verdict"], "runtime_error");
  EXPECT_EQ(g["score"], 0);
  EXPECT_NE(g["criteria"][0]["feedback"].get<std::string>().find("crashed (SIGSEGV)"),
            std::string::npos)
      << g["criteria"][0];
  EXPECT_EQ(g["criteria"][1]["status"], "not_run");
}

TEST_F(GradeCommandTest, AProgramThatNeverReturnsToItsEventLoopGetsAGrade) {
  const std::string src = write("loop/patrat.c", patrat_with("for (;;) Sleep(100);"));
  const Result r = glgrade("grade -a lab02/app1 " + src + " --out " + tmp + "/g --lang en");
  ASSERT_EQ(r.status, 0) << r.output;
  const json g = read_json(tmp + "/g/grade.json");
  EXPECT_EQ(g["verdict"], "time_limit") << g.dump(1);
  EXPECT_EQ(g["score"], 0);
  EXPECT_NE(g["verdict_text"].get<std::string>().find("never came back to its event loop"),
            std::string::npos)
      << g["verdict_text"];
}

TEST_F(GradeCommandTest, AProgramThatSpinsIsStoppedAtItsScenariosCpuLimitNotTheCeiling) {
  // lab02/app1's reference takes ~0.15 s of CPU: the limit is the 2 s floor, not the 5 s ceiling.
  const std::string src = write("spin/patrat.c", patrat_with("for (volatile int i = 1; i;) {}"));
  const Result r = glgrade("grade -a lab02/app1 " + src + " --out " + tmp + "/g --lang en");
  ASSERT_EQ(r.status, 0) << r.output;
  const json g = read_json(tmp + "/g/grade.json");
  EXPECT_EQ(g["verdict"], "time_limit") << g.dump(1);
  const json run = read_json(tmp + "/g/runs/keys/run.json");
  EXPECT_NE(run.value("verdict_detail", "").find("(limit 2.0 s)"), std::string::npos)
      << run.value("verdict_detail", "");
}

TEST_F(GradeCommandTest, AProgramThatNeverDrawsItsFirstFrameIsStoppedOnceNotInEveryScenario) {
  // lab06/app1's three scenarios start alike (a 400x400 window, a capture first): what stopped
  // one before its first frame would stop the others, so they are not run again. The one with
  // the most CPU (from its reference's) runs.
  const std::string src = write("spin6/robot.c", patrat_with("for (volatile int i = 1; i;) {}"));
  const Result r = glgrade("grade -a lab06/app1 " + src + " --out " + tmp + "/g --lang en");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(read_json(tmp + "/g/grade.json")["verdict"], "time_limit");
  std::vector<std::string> ran;
  std::vector<json> not_run;
  for (const char* id : {"shoulder", "elbow", "up_down"}) {
    const json run = read_json(tmp + "/g/runs/" + id + "/run.json");
    EXPECT_EQ(run["verdict"], "time_limit") << id;
    if (run.value("runner", "") == "not run") {
      not_run.push_back(run);
    } else {
      ran.push_back(id);
      EXPECT_NE(run.value("verdict_detail", "").find("CPU time"), std::string::npos) << run;
    }
  }
  ASSERT_EQ(ran.size(), 1u);
  ASSERT_EQ(not_run.size(), 2u);
  for (const json& run : not_run) EXPECT_EQ(run.value("stopped_like", ""), ran[0]) << run;
}

TEST_F(GradeCommandTest, ACxxHandInIsBuiltOnceForAllScenariosAndGetsFullMarks) {
  // lab06/app1's reference as C++: gcc builds it for the scenario run first, and its shared
  // object goes to the other two (run/shared_build.h), which draw what the reference draws.
  std::ifstream in(std::string(SOURCE_DIR) + "/reference_labs/lab06/app1_robot.c");
  const std::string src =
      write("cxx/robot.cpp", std::string(std::istreambuf_iterator<char>(in), {}));
  const Result r = glgrade("grade -a lab06/app1 " + src + " --out " + tmp + "/g --lang en");
  ASSERT_EQ(r.status, 0) << r.output;
  const json g = read_json(tmp + "/g/grade.json");
  EXPECT_EQ(g["verdict"], "ok");
  EXPECT_EQ(g["score"], g["max_score"]);
  int built = 0, reused = 0;
  for (const char* id : {"shoulder", "elbow", "up_down"}) {
    const json c = read_json(tmp + "/g/runs/" + id + "/run.json")["compile"];
    EXPECT_EQ(c["compiler"], "gcc") << id;
    if (c.value("reused", false)) {
      ++reused;
      EXPECT_FALSE(c.contains("step")) << id << ": no compile ran";
    } else {
      ++built;
      EXPECT_TRUE(c.contains("step")) << id;
    }
  }
  EXPECT_EQ(built, 1);
  EXPECT_EQ(reused, 2);
}

TEST_F(GradeCommandTest, ACompileErrorShowsTheStudentsFileAndLine) {
  const std::string src = write("err/patrat.c", patrat_with("glClear(GL_COLOR_BUFFER_BIT)\n glFlush();"));
  const Result r = glgrade("grade -a lab02/app1 " + src + " --out " + tmp + "/g --lang en");
  ASSERT_EQ(r.status, 0) << r.output;
  const json g = read_json(tmp + "/g/grade.json");
  EXPECT_EQ(g["verdict"], "compile_error");
  EXPECT_NE(g["diagnostics"].get<std::string>().find("patrat.c:6"), std::string::npos)
      << g["diagnostics"];
}

TEST_F(GradeCommandTest, AssignmentsListsEveryRubricWithItsTitle) {
  const Result r = glgrade("assignments --lang ro");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("lab02/app1"), std::string::npos);
  EXPECT_NE(r.output.find("Pătratul translatat sus-jos cu săgețile"), std::string::npos) << r.output;
}

TEST_F(GradeCommandTest, CheckFailsNamingTheVariantThatDoesNotLoseWhatItSays) {
  std::ifstream in(std::string(SOURCE_DIR) + "/rubrics/lab02/app1.json");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // The variant that moves the square at start claims to lose a criterion it keeps.
  text.replace(text.find("\"loses\": [\"initial\"]"), 20, "\"loses\": [\"up_moves_up\"]");
  const std::string ref = std::string(SOURCE_DIR) + "/reference_labs/";
  for (std::size_t p; (p = text.find("../../reference_labs/")) != std::string::npos;)
    text.replace(p, 21, ref);
  write("rubrics/lab02/app1.json", text);
  fs::copy_file(std::string(SOURCE_DIR) + "/rubrics/lab02/app1.golden.json",
                tmp + "/rubrics/lab02/app1.golden.json");
  const Result r = glgrade("check --rubrics " + tmp + "/rubrics lab02/app1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL lab02/app1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bug_moved_at_start.c): must lose exactly up_moves_up, loses initial"),
            std::string::npos)
      << r.output;
}

}  // namespace
