// tcc compiles a submission against the prefix header flattened at build time
// (build/flatten_prefix.py): the same declarations and macros as the real headers give gcc,
// without the headers' own folders or tcc's predefined names baked in.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "harness.h"
#include "run/run.h"

namespace glgrade::testing {
namespace {

std::string flattened_prefix() {
  std::ifstream in(run::Install::from_build().runtime_dir + "/tcc/glgrade_prefix.h");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(TccPrefixTest, TheFlattenedPrefixHasTheHeadersMacrosAndNoFoldersOrPredefinedNames) {
  const std::string text = flattened_prefix();
  ASSERT_FALSE(text.empty()) << "runtime/tcc/glgrade_prefix.h is missing";
  EXPECT_NE(text.find("#define GLGRADE_PREFIX_H"), std::string::npos);
  EXPECT_NE(text.find("#define GL_TRIANGLES"), std::string::npos);
  EXPECT_NE(text.find("#define AUX_LEFTBUTTON"), std::string::npos);
  EXPECT_NE(text.find("#undef"), std::string::npos) << "the headers' #undefs kept in place";
  EXPECT_FALSE(std::regex_search(text, std::regex("^# *[0-9]+ \"", std::regex::multiline)))
      << "no line markers: they would name the build machine's folders";
  EXPECT_EQ(text.find("__BASE_FILE__"), std::string::npos) << "tcc's own, per compile";
  EXPECT_EQ(text.find("#define __TINYC__"), std::string::npos);
}

// Macros, function-like macros, types and sizes from every header of the prefix, printed: tcc
// (with the flattened prefix) and gcc (with the real headers, precompiled) print the same.
const char* kProbe = R"(#include <windows.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>
#include <stdio.h>
static int sum(int n, ...) {
  va_list ap; int s = 0, i;
  va_start(ap, n);
  for (i = 0; i < n; ++i) s += va_arg(ap, int);
  va_end(ap);
  return s;
}
int main(int argc, char** argv) {
  struct tm t;
  assert(argc >= 0);
  printf("%d %d %d %d %d\n", RAND_MAX, EOF, INT_MAX, CHAR_BIT, (int)(FLT_EPSILON * 1e9));
  printf("%d %d %d %d\n", isdigit('5') != 0, toupper('a'), isspace('\t') != 0, tolower('Q'));
  printf("%d %d %d\n", (int)sizeof(t), (int)offsetof(struct tm, tm_year), (int)sizeof(FILE));
  printf("%d %d %d %d\n", GL_TRIANGLES, GL_LIGHT0, GLU_FILL, AUX_LEFTBUTTON);
  printf("%d %d %d\n", (int)sizeof(DWORD), (int)sizeof(BOOL), (int)sizeof(GLdouble));
  printf("%d %.4f %d %d\n", sum(3, 1, 2, 3), sqrt(2.0), abs(-4), (int)strlen("abc"));
  printf("%d %d\n", (int)sizeof(time_t), SEEK_END);
  return 0;
}
)";

TEST(TccPrefixTest, TccAndGccSeeTheSameDeclarationsAndMacros) {
  Program t{{{"probe.c", kProbe}}};
  Program g = t;
  g.compiler = build::Compiler::gcc;
  RunOut a = run(t), b = run(g);
  ASSERT_EQ(a.run["compile"].value("compiler", ""), "tcc") << a.run["compile"].dump(2);
  ASSERT_EQ(b.run["compile"].value("compiler", ""), "gcc");
  ASSERT_EQ(a.run["verdict"], "ok") << a.run.dump(2);
  const std::string out = a.run.value("stdout", "");
  EXPECT_NE(out.find("2147483647 -1 2147483647 8 119"), std::string::npos) << out;
  EXPECT_EQ(out, b.run.value("stdout", ""));
}

}  // namespace
}  // namespace glgrade::testing
