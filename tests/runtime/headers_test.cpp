// Submissions as Visual C accepted them compile and run unmodified.
#include <gtest/gtest.h>

#include "harness.h"

namespace glgrade::testing {
namespace {

const std::array<int, 3> kGreen = {0, 255, 0};

std::string body(const std::string& includes, const std::string& entry = "void main(void)") {
  return includes +
         "\nvoid CALLBACK display(void) { glClearColor(0,1,0,1); glClear(GL_COLOR_BUFFER_BIT);"
         " glFlush(); }\n" +
         entry +
         " {\n  auxInitDisplayMode(AUX_SINGLE | AUX_RGB); auxInitPosition(0, 0, 20, 20);\n"
         "  auxInitWindow(\"h\"); auxMainLoop(display);\n}\n";
}

void expect_green(const Program& p) {
  RunOut r = run(p);
  ASSERT_EQ(r.run["verdict"], "ok") << r.run["compile"].dump(1);
  EXPECT_EQ(r.frames.at("initial").at(5, 5), kGreen);
}

struct Spelling {
  const char* name;
  const char* includes;
};

class HeaderSpellingTest : public ::testing::TestWithParam<Spelling> {};

TEST_P(HeaderSpellingTest, CompilesAndRuns) {
  Program p;
  p.files["prog.c"] = body(GetParam().includes);
  expect_green(p);
}

INSTANTIATE_TEST_SUITE_P(
    EverySpelling, HeaderSpellingTest,
    ::testing::Values(
        Spelling{"Standard", "#include <GL/gl.h>\n#include <GL/glu.h>\n#include <GL/glaux.h>"},
        Spelling{"CourseHeader", "#include \"glos.h\"\n#include <GL/glaux.h>"},
        Spelling{"CourseHeaderUpperCase", "#include \"GLOS.H\"\n#include <GL/glaux.h>"},
        Spelling{"CourseHeaderMixedCase", "#include \"Glos.h\"\n#include <GL/glaux.h>"},
        Spelling{"Backslashes",
                 "#include <windows.h>\n#include <GL\\gl.h>\n#include <GL\\glaux.h>"},
        Spelling{"LowerCaseBackslashes", "#include <gl\\glu.h>\n#include <gl\\glaux.h>"},
        Spelling{"Bare", "#include \"gl.h\"\n#include \"glu.h\"\n#include \"glaux.h\""},
        Spelling{"WindowsHeaderCapitalised", "#include <Windows.h>\n#include <GL/glaux.h>"},
        Spelling{"MsvcOnlyHeaders",
                 "#include \"stdafx.h\"\n#include <conio.h>\n#include <tchar.h>\n"
                 "#include <corecrt_math.h>\n#include <mmsystem.h>\n#include <GL/glaux.h>"},
        Spelling{"PragmaCommentLib",
                 "#pragma comment(lib, \"opengl32.lib\")\n#pragma comment(lib, \"glaux.lib\")\n"
                 "#include <GL/glaux.h>"},
        Spelling{"SystemHeaderInCapitals", "#include <MATH.H>\n#include <GL/glaux.h>"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SubmissionTest, CppFileWithVoidMainCompilesAsCpp) {
  Program p;
  p.files["prog.cpp"] = body(
      "#include <GL/glaux.h>\n#include <iostream>\n"
      "static bool cpp = __cplusplus > 0;");
  expect_green(p);
}

TEST(SubmissionTest, WinMainIsAnEntryPointInC) {
  Program p;
  p.files["win.c"] = body("#include <windows.h>\n#include <GL/glaux.h>",
                          "int APIENTRY WinMain(HINSTANCE i, HINSTANCE p, LPSTR c, int s)");
  expect_green(p);
}

TEST(SubmissionTest, WinMainIsAnEntryPointInCpp) {
  Program p;
  p.files["win.cpp"] = body("#include <windows.h>\n#include <GL/glaux.h>",
                            "int WINAPI WinMain(HINSTANCE i, HINSTANCE p, LPSTR c, int s)");
  expect_green(p);
}

TEST(SubmissionTest, CFileIsPermissiveAboutImplicitDeclarationsAsMsvcWas) {
  Program p;
  // No <string.h>, no <stdlib.h>: strlen and malloc as Visual C let students use them;
  // `for (int i...)`, and a user header included with another case.
  p.files["Util.H"] = "static int twice(int x) { return 2 * x; }\n";
  p.files["prog.c"] = body(
      "#include <GL/glaux.h>\n#include \"util.h\"\n"
      "static int f(void) { char* s = malloc(4); int n = 0;"
      " for (int i = 0; i < 2; i++) n += twice(strlen(\"ab\")); free(s);"
      " return n; }");
  expect_green(p);
}

// Globals and functions a Visual C program could name freely, since only windows.h and the GL
// headers are included, though glibc declares them; and a second file that calls one of them.
const char* kVisualCFreeNames =
    "#include <windows.h>\n#include <GL/gl.h>\n#include <GL/glu.h>\n#include <GL/glaux.h>\n"
    "static int time = 0;\nint clock = 1;\nGLfloat y0 = 0.25f, y1 = 0.75f, j0, j1;\n"
    "int index[3] = {1, 2, 3};\nint signal, select, remove;\nstatic double exp = 2.0;\n"
    "float random(int n) { return (float)(n % 7); }\n"
    "float half_random(int n);\n"
    "void CALLBACK display(void) {\n"
    "  glClearColor(time, (clock + time) * half_random(index[1]), y0 + y1 - 1.0f + j0 + j1"
    " + signal + select + remove + (float)(exp - 2.0), 1);\n"
    "  glClear(GL_COLOR_BUFFER_BIT); glFlush(); }\n"
    "int main(void) { auxInitDisplayMode(AUX_SINGLE | AUX_RGB); auxInitPosition(0, 0, 20, 20);\n"
    "  auxInitWindow(\"names\"); auxMainLoop(display); return 0; }\n";
const char* kCallsRandom =
    "float random(int n);\nfloat half_random(int n) { return random(n) / 2; }\n";

struct Build {
  const char* name;
  const char* ext;
  build::Compiler compiler;
};

void PrintTo(const Build& b, std::ostream* os) {
  *os << b.name;
}

class FreeNamesTest : public ::testing::TestWithParam<Build> {};

TEST_P(FreeNamesTest, LibraryNamesVisualCLeftFreeAreTheProgramsOwn) {
  Program p;
  p.files[std::string("names.") + GetParam().ext] = kVisualCFreeNames;
  p.files[std::string("util.") + GetParam().ext] = kCallsRandom;
  p.compiler = GetParam().compiler;
  RunOut r = run(p);
  ASSERT_EQ(r.run["verdict"], "ok") << r.run["compile"].dump(1);
  EXPECT_EQ(r.run["compile"]["compiler"],
            GetParam().compiler == build::Compiler::tcc ? "tcc" : "gcc");
  EXPECT_EQ(r.frames.at("initial").at(5, 5), kGreen);  // random(2) / 2 == 1 with clock == 1
  // Renamed: the ones the prefix declares too; signal (no <signal.h>) and display are untouched.
  const std::string renamed = r.run["renames"].dump();
  for (const char* n : {"\"time\"", "\"random\"", "\"y1\"", "\"exp\""})
    EXPECT_NE(renamed.find(n), std::string::npos) << n << " in " << renamed;
  for (const char* n : {"\"signal\"", "\"display\"", "\"half_random\""})
    EXPECT_EQ(renamed.find(n), std::string::npos) << n << " in " << renamed;
}

TEST_P(FreeNamesTest, CompileErrorsNameTheGradersHeadersByAShortName) {
  // strlen redeclared with another type: the note points into the prefix's C library.
  Program p;
  p.files[std::string("bad.") + GetParam().ext] =
      body("#include <GL/glaux.h>\nchar strlen(const char*);");
  p.compiler = GetParam().compiler;
  RunOut r = run(p);
  ASSERT_EQ(r.run["verdict"], "compile_error");
  const std::string d = r.run["compile"]["diagnostics"];
  EXPECT_NE(d.find("bad."), std::string::npos) << d;
  for (const char* grader : {"harness/include", "/runtime", "/glgrade/"})
    EXPECT_EQ(d.find(grader), std::string::npos) << grader << " in:\n" << d;
}

INSTANTIATE_TEST_SUITE_P(CAndCxx, FreeNamesTest,
                         ::testing::Values(Build{"CInMemoryByTcc", "c", build::Compiler::tcc},
                                           Build{"CByGcc", "c", build::Compiler::gcc},
                                           Build{"CxxByGcc", "cpp", build::Compiler::gcc}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SubmissionTest, UndeclaredCallsWorkAsCAllowedWithBothCompilers) {
  for (build::Compiler c : {build::Compiler::tcc, build::Compiler::gcc}) {
    Program p;
    // strlen without <string.h>, and a function called before its definition (implicit int).
    p.files["prog.c"] = body(
        "#include <windows.h>\n#include <GL/glaux.h>\n"
        "static int f(void) { return (int)strlen(\"ab\") + later(1); }\n"
        "int later(int x) { return x; }");
    p.compiler = c;
    expect_green(p);
  }
}

TEST(SubmissionTest, UnicodeIdentifierCompiles) {
  Program p;
  p.files["prog.c"] = body("#include <GL/glaux.h>\nstatic int sferă = 1;");
  expect_green(p);
}

TEST(SubmissionTest, MessageBoxAndGetchDoNotBlock) {
  Program p;
  p.files["prog.c"] =
      "#include <windows.h>\n#include <conio.h>\n#include <stdio.h>\n"
      "int main(void) { int b = MessageBox(NULL, \"salut\", \"titlu\", MB_OK);"
      " int k = _getch(); printf(\"%d %d\\n\", b, k); return 0; }\n";
  RunOut r = run(p);
  EXPECT_EQ(r.run["stdout"], "1 27\n");
  ASSERT_FALSE(r.run["logs"].empty());
  EXPECT_NE(r.run["logs"][0].get<std::string>().find("salut"), std::string::npos);
}

TEST(SubmissionTest, CompileErrorsPointAtTheStudentsFileAndLine) {
  Program p;
  p.files["patrat.c"] =
      "#include \"glos.h\"\n#include <GL\\glaux.h>\n\nvoid f(void) {\n"
      "  int x = ;\n}\n";
  RunOut r = run(p);
  EXPECT_EQ(r.run["verdict"], "compile_error");
  EXPECT_EQ(r.run["outcome"], "not_run");
  EXPECT_NE(r.run["compile"]["diagnostics"].get<std::string>().find("patrat.c:5:"),
            std::string::npos)
      << r.run["compile"]["diagnostics"];
}

TEST(SubmissionTest, CallingAFunctionThatDoesNotExistIsALinkErrorNamingIt) {
  Program p;
  p.files["glut.c"] = body(
      "#include <GL/glaux.h>\nvoid glutInit(int*, char**);\n"
      "static void g(void) { glutInit(0, 0); }\n"
      "void CALLBACK unused(void) { g(); }");
  RunOut r = run(p);
  EXPECT_EQ(r.run["verdict"], "compile_error");
  EXPECT_NE(r.run["compile"]["diagnostics"].get<std::string>().find("glutInit"), std::string::npos);
}

TEST(SubmissionTest, TextureFileIsReadRelativeToTheSubmissionWithAWindowsPath) {
  // A 2x2 24-bit BMP: bottom row blue, green; top row red, white.
  const unsigned char px[16] = {255, 0, 0, 0, 255, 0, 0, 0, 0, 0, 255, 255, 255, 255, 0, 0};
  const std::string bmp = bmp24(2, 2, std::string(reinterpret_cast<const char*>(px), 16));
  Program p;
  p.files["covor.bmp"] = bmp;
  p.files["tex.c"] = body(
      "#include <GL/glaux.h>\n"
      "static void CALLBACK show(void) {\n"
      "  AUX_RGBImageRec* im = auxDIBImageLoad(\".\\\\COVOR.bmp\");\n"
      "  if (!im) { printf(\"null\\n\"); return; }\n"
      "  printf(\"%d %d %d %d %d %d %d\\n\", im->sizeX, im->sizeY, im->data[0], im->data[1],"
      " im->data[2], im->data[6], im->data[7]);\n}\n"
      "#define auxMainLoop(d) (show(), auxMainLoop(d))");
  RunOut r = run(p);
  // First texel: the bottom-left one (blue), in RGB order; the third (top left): red.
  EXPECT_EQ(r.run["stdout"], "2 2 0 0 255 255 0\n");
}

}  // namespace
}  // namespace glgrade::testing
