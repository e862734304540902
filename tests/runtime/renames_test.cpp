// Which of a submission's names collide with the prefix header's C library, and get renamed.
#include "build/renames.h"

#include <gtest/gtest.h>

namespace glgrade::build {
namespace {

using Names = std::set<std::string>;

TEST(FileScopeDefinitionsTest, VariablesFunctionsTypedefsAndEnumeratorsAreDefinitions) {
  EXPECT_EQ(file_scope_definitions("static int time = 0;\n"
                                   "GLfloat y0, y1 = 1.0f, *j0, j1[4] = {1, 2};\n"
                                   "float random(int n) { int index = n; return index; }\n"
                                   "typedef struct { int x; } remove;\n"
                                   "enum { select = 2, signal } mode;\n"
                                   "void (CALLBACK *exp)(void);\n"
                                   "struct point { int clock; } origin;\n"),
            (Names{"time", "y0", "y1", "j0", "j1", "random", "remove", "select", "signal", "mode",
                   "exp", "origin"}));
}

TEST(FileScopeDefinitionsTest, DeclarationsLocalsMembersAndParametersAreNot) {
  EXPECT_EQ(file_scope_definitions("double exp(double);\n"
                                   "extern int time;\n"
                                   "extern \"C\" double sqrt(double x);\n"
                                   "struct s { int index; float y1; };\n"
                                   "void draw(int clock, float y0);\n"
                                   "void f(void) { int remove = 1; static int signal; }\n"),
            (Names{"f"}));
}

TEST(FileScopeDefinitionsTest, CallsInInitializersAreUsesNotDefinitions) {
  EXPECT_EQ(file_scope_definitions("static double r = sqrt(2.0), t = exp(1.0);\n"
                                   "int t0 = clock(), n = sizeof(index);\n"),
            (Names{"r", "t", "t0", "n"}));
}

TEST(FileScopeDefinitionsTest, CommentsLiteralsAndPreprocessorLinesAreSkipped) {
  EXPECT_EQ(file_scope_definitions("/* int time; */ // int clock;\n"
                                   "#define random(n) (rand() % (n))\n"
                                   "#define LONG \\\n  int index;\n"
                                   "const char* s = \"int y0;\"; char c = ';';\n"
                                   "const char* r = R\"x(int y1;)x\";\n"
                                   "double e = 1e-5, h = 0x1fUL;\n"),
            (Names{"s", "c", "r", "e", "h"}));
}

TEST(FileScopeDefinitionsTest, CxxScopesAreSeenAsTheCompilerSeesThem) {
  EXPECT_EQ(file_scope_definitions("namespace geo { int time; }\n"
                                   "namespace { int clock; }\n"
                                   "extern \"C\" { int y0; }\n"
                                   "class Cam { public: int index(); float y1; };\n"
                                   "int Cam::index() { return 0; }\n"
                                   "Cam::Cam() : j0(1), j1(2) {}\n"
                                   "template <typename T> T select(T a, T b) { return a; }\n"
                                   "using namespace std;\n"
                                   "std::vector<int> remove;\n"),
            (Names{"clock", "y0", "select", "remove"}));
}

TEST(FileScopeDefinitionsTest, BrokenTextNeverStopsTheScan) {
  EXPECT_EQ(file_scope_definitions("}} int time; { int y0; } \"unterminated\n int index;"),
            (Names{"time", "index"}));
  EXPECT_EQ(file_scope_definitions("int clock; void f(void) { int y0;"), (Names{"clock", "f"}));
  EXPECT_EQ(file_scope_definitions(""), Names{});
  EXPECT_EQ(file_scope_definitions("int a[(;"), Names{"a"});
}

TEST(PrefixCollisionsTest, OnlyNamesTheLanguagesLibraryDeclaresAreRenamed) {
  const Names defined = {"time", "y1", "index", "display", "myinit", "near", "WinMain"};
  EXPECT_EQ(prefix_collisions(defined, true, false),
            (std::vector<std::string>{"index", "time", "y1"}));
  EXPECT_EQ(prefix_collisions(defined, false, true),
            (std::vector<std::string>{"index", "time", "y1"}));
  EXPECT_TRUE(prefix_collisions(defined, false, false).empty());
}

TEST(RenamesHeaderTest, EachNameIsUndefinedThenRenamed) {
  EXPECT_NE(renames_header({"time"}).find("#undef time\n#define time glgrade_student_time\n"),
            std::string::npos);
}

TEST(TidyDiagnosticsTest, TheGradersFoldersAndRenamesDoNotShow) {
  const std::string raw =
      "In file included from /opt/g/runtime/pch/glgrade_prefix.h:17,\n"
      "                 from <command-line>:\n"
      "/usr/include/time.h:76:15: note: previous declaration of 'time'\n"
      "/box/glgrade_renames.h:3:14: note: in definition of macro 'time'\n"
      "prog.c: In function 'glgrade_user_main':\n"
      "prog.c:4:5: error: 'glgrade_student_time' undeclared\n";
  EXPECT_EQ(tidy_diagnostics(raw, {"/opt/g/runtime/pch/", "/glgrade/include"}),
            "In file included from <glgrade>/glgrade_prefix.h:17,\n"
            "                 from <command-line>:\n"
            "/usr/include/time.h:76:15: note: previous declaration of 'time'\n"
            "prog.c: In function 'main':\n"
            "prog.c:4:5: error: 'time' undeclared\n");
}

}  // namespace
}  // namespace glgrade::build
