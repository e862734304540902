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
