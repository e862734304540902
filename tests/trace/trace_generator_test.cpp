// The generator refuses what it cannot parse (a silently missing wrapper would under-report the
// student's calls) and handles the forms real headers use.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "student_so.h"

namespace glgrade::trace::testing {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class TraceGenerator : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string t = (fs::temp_directory_path() / "trace-gen-XXXXXX").string();
    ASSERT_NE(mkdtemp(t.data()), nullptr);
    dir_ = t;
    gl_ = slurp(GLGRADE_TEST_GL_H);
    aux_ = slurp(GLGRADE_TEST_AUX_H);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs the generator on the (possibly amended) headers; returns its exit status.
  int run(std::string* output) {
    std::ofstream(dir_ / "gl.h") << gl_;
    std::ofstream(dir_ / "glaux.h") << aux_;
    std::string cmd = std::string(GLGRADE_TEST_PYTHON) + " " + GLGRADE_TEST_GENERATOR + " --gl " +
                      (dir_ / "gl.h").string() + " --glu " + GLGRADE_TEST_GLU_H + " --aux " +
                      (dir_ / "glaux.h").string() + " --out-dir " + (dir_ / "gen").string() +
                      " --rsp " + (dir_ / "w.rsp").string();
    return run_command(cmd, output);
  }

  fs::path dir_;
  std::string gl_, aux_;
};

TEST_F(TraceGenerator, RealHeadersGenerate) {
  std::string out;
  ASSERT_EQ(run(&out), 0) << out;
  EXPECT_NE(out.find("not wrapped: glBlendEquationSeparateATI"), std::string::npos) << out;
  EXPECT_NE(slurp(dir_ / "w.rsp").find("--wrap=auxSolidTeapot\n"), std::string::npos);
}

TEST_F(TraceGenerator, FailsWithTheTextOfAnUnparsablePrototype) {
  gl_ += "\nGLAPI void GLAPIENTRY glBroken( void (*cb)(int) );\n";
  std::string out;
  EXPECT_NE(run(&out), 0);
  EXPECT_NE(out.find("glBroken( void (*cb)(int) )"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir_ / "w.rsp"));
}

TEST_F(TraceGenerator, FailsOnAnAuxFunctionDeclaredWithoutApientry) {
  aux_ += "\nvoid auxForgotten(int x);\n";
  std::string out;
  EXPECT_NE(run(&out), 0);
  EXPECT_NE(out.find("auxForgotten(int x)"), std::string::npos) << out;
}

TEST_F(TraceGenerator, FailsOnConflictingRedeclaration) {
  gl_ += "\nGLAPI void GLAPIENTRY glVertex3f( GLdouble x, GLdouble y, GLdouble z );\n";
  std::string out;
  EXPECT_NE(run(&out), 0);
  EXPECT_NE(out.find("conflicting declarations"), std::string::npos) << out;
}

TEST_F(TraceGenerator, MultiLinePrototypesAndUnnamedOrArrayParameters) {
  gl_ +=
      "\nGLAPI const GLubyte * GLAPIENTRY\n   glTestOnly( GLenum,\n"
      "      const GLfloat m[16], /* comment */ GLint *  );\n";
  std::string out;
  ASSERT_EQ(run(&out), 0) << out;
  std::string cpp = slurp(dir_ / "gen" / "trace_wrap_gl.cpp");
  EXPECT_NE(cpp.find("const GLubyte* __wrap_glTestOnly(GLenum a0, const GLfloat a1[16], GLint* "
                     "a2)"),
            std::string::npos);
  EXPECT_NE(cpp.find("return glTestOnly(a0, a1, a2);"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "w.rsp").find("--wrap=glTestOnly\n"), std::string::npos);
}

}  // namespace
}  // namespace glgrade::trace::testing
