// Which compiler builds a submission, and what the student sees when the fast one cannot:
// tcc in the runner for C, gcc for C++ and for anything tcc refuses (with gcc's diagnostics).
#include <gtest/gtest.h>

#include "harness.h"
#include "run/run.h"

namespace glgrade::testing {
namespace {

const std::string kRedSquare =
    aux_program("",
                "glClearColor(0,0,0,1); glClear(GL_COLOR_BUFFER_BIT); glColor3f(1,0,0);\n"
                "glRectf(50, 50, 150, 150); glFlush();",
                "");

std::string compiler_of(const RunOut& r) {
  return r.run["compile"].value("compiler", "");
}

TEST(CompilerChoiceTest, PlainCIsBuiltInMemoryByTcc) {
  RunOut r = run({{{"patrat.c", kRedSquare}}});
  EXPECT_EQ(compiler_of(r), "tcc") << r.run.dump(2);
  EXPECT_EQ(r.run["verdict"], "ok");
  EXPECT_EQ(r.frames.at("initial").at(100, 100), (std::array<int, 3>{255, 0, 0}));
}

TEST(CompilerChoiceTest, CxxIsBuiltByGccAndSaysWhy) {
  RunOut r = run({{{"patrat.cpp", kRedSquare}}});
  EXPECT_EQ(compiler_of(r), "gcc");
  EXPECT_EQ(r.run["compile"].value("not_tcc", ""), "patrat.cpp is C++");
  EXPECT_EQ(r.frames.at("initial").at(100, 100), (std::array<int, 3>{255, 0, 0}));
}

TEST(CompilerChoiceTest, CxxThatVisualCxxTakesByDefaultBuildsAndRuns) {
  // C++14, Visual C++'s default: a `register` variable and a `bool` incremented, both refused
  // by g++'s own default (C++17: "use of an operand of type 'bool' in 'operator++' is
  // forbidden"), so this fails if the build goes back to it.
  RunOut r = run({{{"patrat.cpp",
                    aux_program("static bool g_drawn;", "register int k = 1; g_drawn++;\n"
                                    "glClearColor(0,0,0,1); glClear(GL_COLOR_BUFFER_BIT);\n"
                                    "if (g_drawn && k) glColor3f(1,0,0);\n"
                                    "glRectf(50, 50, 150, 150); glFlush();",
                                    "")}}});
  EXPECT_EQ(compiler_of(r), "gcc");
  ASSERT_EQ(r.run["verdict"], "ok") << r.run.dump(2);
  EXPECT_EQ(r.frames.at("initial").at(100, 100), (std::array<int, 3>{255, 0, 0}));
}

TEST(CompilerChoiceTest, ConstructorAttributeGoesToGccWhichRunsIt) {
  // tcc's in-memory output would never call the constructor; gcc's dlopen does.
  RunOut r = run({{{"patrat.c",
                    "static int g_red;\n"
                    "__attribute__((constructor)) static void init(void) { g_red = 1; }\n" +
                        aux_program("",
                                    "glClearColor(g_red,0,0,1); "
                                    "glClear(GL_COLOR_BUFFER_BIT); glFlush();",
                                    "")}}});
  EXPECT_EQ(compiler_of(r), "gcc");
  EXPECT_NE(r.run["compile"].value("not_tcc", "").find("constructor"), std::string::npos);
  EXPECT_EQ(r.frames.at("initial").at(10, 10), (std::array<int, 3>{255, 0, 0}));
}

TEST(CompilerChoiceTest, WhatTccCannotCompileGccBuildsAndTheRunSaysTccsReason) {
  // Nested functions are a GNU extension tcc does not have.
  RunOut r = run({{{"patrat.c", aux_program("",
                                            "int red(void) { return 1; }\n"
                                            "glClearColor(red(),0,0,1); "
                                            "glClear(GL_COLOR_BUFFER_BIT); glFlush();",
                                            "")}}});
  EXPECT_EQ(compiler_of(r), "gcc") << r.run.dump(2);
  EXPECT_EQ(r.run["verdict"], "ok");
  EXPECT_NE(r.run["compile"].value("not_tcc", ""), "");
  EXPECT_EQ(r.frames.at("initial").at(10, 10), (std::array<int, 3>{255, 0, 0}));
}

TEST(CompilerChoiceTest, CompileErrorsAreGccsWithTheStudentsFileAndLine) {
  RunOut r = run({{{"patrat.c", "#include <GL/glaux.h>\nvoid main(void) {\n  int x = ;\n}\n"}}});
  EXPECT_EQ(r.run["verdict"], "compile_error");
  EXPECT_EQ(compiler_of(r), "gcc");
  const std::string d = r.run["compile"].value("diagnostics", "");
  EXPECT_NE(d.find("patrat.c:3:"), std::string::npos) << d;
  EXPECT_NE(d.find("error:"), std::string::npos) << d;
  // tcc's own message is kept beside gcc's, naming the file.
  EXPECT_NE(r.run["compile"].value("not_tcc", "").find("patrat.c:"), std::string::npos)
      << r.run["compile"].dump(2);
}

TEST(CompilerChoiceTest, CallToAMissingFunctionIsALinkErrorNamingIt) {
  RunOut r = run({{{"patrat.c", aux_program("void helper(void);", "helper(); glFlush();", "")}}});
  EXPECT_EQ(r.run["verdict"], "compile_error");
  EXPECT_NE(r.run["compile"].value("diagnostics", "").find("helper"), std::string::npos);
  EXPECT_NE(r.run["compile"].value("not_tcc", "").find("helper"), std::string::npos);
}

TEST(CompilerChoiceTest, ProgramsOwnFunctionsAndGlobalsWinOverLibcNames) {
  // usleep is redirected to the virtual clock only where the program does not define it; sync
  // is a libc function, here a student's global. Either build must use the program's own.
  const std::string src =
      "#include <GL/glaux.h>\n"
      "static int g_calls;\n"
      "double sync = 0.25;\n"
      "int usleep(unsigned us) { g_calls++; return 0; }\n" +
      aux_program("",
                  "usleep(5); sync = sync * 4;\n"
                  "glClearColor(g_calls > 0 && sync == 1.0, 0, 0, 1); "
                  "glClear(GL_COLOR_BUFFER_BIT); glFlush();",
                  "");
  for (auto c : {build::Compiler::tcc, build::Compiler::gcc}) {
    Program p{{{"patrat.c", src}}};
    p.compiler = c;
    RunOut r = run(p);
    EXPECT_EQ(r.run["verdict"], "ok") << build::to_string(c) << r.run.dump(2);
    EXPECT_EQ(r.frames.at("initial").at(10, 10), (std::array<int, 3>{255, 0, 0}))
        << build::to_string(c);
  }
}

TEST(CompilerChoiceTest, ForcingTccOnCxxIsBadInput) {
  Program p{{{"patrat.cpp", kRedSquare}}};
  p.compiler = build::Compiler::tcc;
  EXPECT_THROW(run(p), run::InputError);
}

TEST(CompilerChoiceTest, ForcedTccReportsItsOwnDiagnosticsWithoutGcc) {
  Program p{{{"patrat.c", "void main(void) { int x = ; }\n"}}};
  p.compiler = build::Compiler::tcc;
  RunOut r = run(p);
  EXPECT_EQ(r.run["verdict"], "compile_error");
  EXPECT_EQ(compiler_of(r), "tcc");
  EXPECT_NE(r.run["compile"].value("diagnostics", "").find("patrat.c:1"), std::string::npos)
      << r.run["compile"].dump(2);
}

TEST(CompilerChoiceTest, SandboxedTccBuildDrawsTheSameAsGcc) {
  Program t{{{"patrat.c", kRedSquare}}, nullptr, true};
  Program g = t;
  g.compiler = build::Compiler::gcc;
  RunOut a = run(t), b = run(g);
  EXPECT_EQ(compiler_of(a), "tcc");
  EXPECT_EQ(compiler_of(b), "gcc");
  EXPECT_EQ(a.run["captures"][0]["sha256"], b.run["captures"][0]["sha256"]);
}

}  // namespace
}  // namespace glgrade::testing
