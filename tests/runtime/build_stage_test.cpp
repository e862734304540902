// The build stage: #include spellings fixed without moving a line; the compiler command.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "build/compile.h"
#include "build/includes.h"

namespace glgrade::build {
namespace {

IncludeResolver resolver() {
  std::set<std::string> present = {"GL/glaux.h", "glos.h", "robot.h", "math.h", "GL/gl.h"};
  return IncludeResolver({"GL/glaux.h", "glos.h", "robot.h"},
                         [present](const std::string& p) { return present.count(p) > 0; });
}

TEST(IncludeFixTest, BackslashesAndCaseBecomeTheRealSpelling) {
  std::vector<IncludeFix> fixes;
  std::string out = fix_includes(
      "#include \"GLOS.H\"\n#include <GL\\glaux.h>\n#  include <gl\\GLAUX.h>\n"
      "#include \"Robot.H\"\n#include <Math.h>\nint x;\n",
      resolver(), &fixes);
  EXPECT_EQ(out,
            "#include \"glos.h\"\n#include <GL/glaux.h>\n#  include <GL/glaux.h>\n"
            "#include \"robot.h\"\n#include <math.h>\nint x;\n");
  ASSERT_EQ(fixes.size(), 5u);
  EXPECT_EQ(fixes[1].line, 2);
  EXPECT_EQ(fixes[1].written, "GL\\glaux.h");
}

TEST(IncludeFixTest, CorrectSpellingsAbsolutePathsAndOtherLinesAreUntouched) {
  const std::string text =
      "#include <GL/gl.h>\n#include \"/etc/shadow\"\n#include \"missing.h\"\n"
      "// #include <GL\\glaux.h> in a comment is left alone\nchar* s = \"#include <X>\";\n";
  std::vector<IncludeFix> fixes;
  EXPECT_EQ(fix_includes(text, resolver(), &fixes), text);
  EXPECT_TRUE(fixes.empty());
}

TEST(IncludeFixTest, LineCountIsPreservedWithCrlfAndNoFinalNewline) {
  std::string out = fix_includes("#include <GL\\glaux.h>\r\nint a;\r\nint b;", resolver());
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 2);
  EXPECT_EQ(out.substr(0, 21), "#include <GL/glaux.h>");
}

TEST(CompileCommandTest, EachFileIsCompiledInItsOwnLanguageAndLinkedWithTheWrapList) {
  Toolchain t{"/inc", "/rt/pch", "/rt"};
  auto c_only = command({".", {"a.c", "b.c"}, "/out/student.so"}, t);
  EXPECT_NE(c_only[0].find("gcc"), std::string::npos);
  auto mixed = command({".", {"a.c", "b.CPP", "notes.txt"}, "/out/student.so"}, t);
  EXPECT_NE(mixed[0].find("g++"), std::string::npos);
  auto pos = [&](const std::string& a) {
    return std::find(mixed.begin(), mixed.end(), a) - mixed.begin();
  };
  EXPECT_EQ(pos("-xc") + 1, pos("a.c"));
  EXPECT_EQ(pos("-xc++") + 1, pos("b.CPP"));
  EXPECT_EQ(pos("notes.txt"), static_cast<long>(mixed.size()));
  EXPECT_LT(pos("-Wl,@/rt/wrap.rsp"), static_cast<long>(mixed.size()));
  EXPECT_LT(pos("-Dmain=glgrade_user_main"), static_cast<long>(mixed.size()));
  EXPECT_EQ(pos("-include") + 1, pos("glgrade_prefix.h"));
}

TEST(CompileCommandTest, CxxIsCompiledInVisualCxxsDefaultDialectAndCAsC) {
  Toolchain t{"/inc", "/rt/pch", "/rt"};
  auto has = [](const std::vector<std::string>& cmd, const std::string& a) {
    return std::find(cmd.begin(), cmd.end(), a) != cmd.end();
  };
  EXPECT_TRUE(has(command({".", {"a.c", "b.cpp"}, "/out/student.so"}, t), "-std=gnu++14"));
  EXPECT_FALSE(has(command({".", {"a.c"}, "/out/student.so"}, t), "-std=gnu++14"));
}

TEST(CompileCommandTest, SourcesAreRecognisedByExtensionWhateverTheCase) {
  EXPECT_TRUE(is_source("patrat.c"));
  EXPECT_TRUE(is_source("ROBOT.C"));
  EXPECT_TRUE(is_source("x.cxx"));
  EXPECT_TRUE(is_cxx("x.cc"));
  EXPECT_FALSE(is_cxx("x.c"));
  EXPECT_FALSE(is_source("covor.bmp"));
  EXPECT_FALSE(is_source("robot.h"));
}

}  // namespace
}  // namespace glgrade::build
