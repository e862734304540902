// The response file, the generated table and the exported wrappers describe the same set of
// functions, and that set is every function the headers declare.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "student_so.h"
#include "trace.h"
#include "trace_table.h"

namespace glgrade::trace::testing {
namespace {

using detail::kFunctionCount;
using detail::kFunctions;
using detail::Lib;

std::vector<std::string> rsp_names() {
  std::ifstream in(GLGRADE_TEST_WRAP_RSP);
  std::vector<std::string> names;
  for (std::string line; std::getline(in, line);) {
    EXPECT_EQ(line.rfind("--wrap=", 0), 0u) << line;
    names.push_back(line.substr(7));
  }
  return names;
}

TEST(TraceWrapList, ResponseFileAndTableListTheSameFunctionsOnce) {
  std::vector<std::string> rsp = rsp_names();
  std::set<std::string> unique(rsp.begin(), rsp.end());
  EXPECT_EQ(unique.size(), rsp.size()) << "duplicate --wrap lines";
  std::set<std::string> table;
  for (const auto& f : kFunctions) table.insert(f.symbol);
  EXPECT_EQ(table.size(), kFunctionCount);
  EXPECT_EQ(unique, table);
}

TEST(TraceWrapList, CoversTheFunctionsLabsUse) {
  std::vector<std::string> rsp = rsp_names();
  std::set<std::string> names(rsp.begin(), rsp.end());
  for (const char* f : {"glVertex3f", "glBegin", "glTexImage2D", "glMap2f", "gluSphere",
                        "gluNurbsCurve", "gluTessCallback", "gluLookAt", "auxSolidTeapot",
                        "auxInitWindowA", "auxInitWindowW", "auxDIBImageLoadA", "auxMainLoop"}) {
    EXPECT_TRUE(names.count(f)) << f;
  }
  // Neither a variable nor the A/W macros are functions the linker could wrap.
  EXPECT_FALSE(names.count("auxRGBMap"));
  EXPECT_FALSE(names.count("auxInitWindow"));
}

TEST(TraceWrapList, EveryFunctionTheHeadersDeclareIsWrapped) {
  // An independent reading of the headers: the preprocessor's, not the generator's parser.
  std::string out;
  std::string cmd = std::string(GLGRADE_TEST_CC) + " -E -P -DGL_GLEXT_LEGACY -I" +
                    GLGRADE_TEST_INCLUDE_DIR + " -x c - <<'EOF'\n" +
                    "#include <GL/gl.h>\n#include <GL/glu.h>\n#include <GL/glaux.h>\nEOF";
  ASSERT_EQ(run_command(cmd, &out), 0) << out;
  std::set<std::string> declared;
  std::regex decl(R"(\b((?:gl|glu|aux)[A-Z]\w*)\s*\()");
  for (std::sregex_iterator it(out.begin(), out.end(), decl), end; it != end; ++it) {
    declared.insert((*it)[1]);
  }
  // Declared by Mesa but not exported by libOSMesa (see gen_wrappers.py).
  declared.erase("glBlendEquationSeparateATI");
  std::vector<std::string> rsp = rsp_names();
  std::set<std::string> wrapped(rsp.begin(), rsp.end());
  EXPECT_GT(declared.size(), 500u);
  EXPECT_EQ(declared, wrapped);
}

TEST(TraceWrapList, AuxAlternativesAreReportedUnderTheMacroName) {
  int checked = 0;
  for (const auto& f : kFunctions) {
    std::string s = f.symbol;
    if (s == "auxInitWindowA" || s == "auxInitWindowW") {
      EXPECT_STREQ(f.reported, "auxInitWindow");
      ++checked;
    }
    if (s == "auxDIBImageLoadA") {
      EXPECT_STREQ(f.reported, "auxDIBImageLoad");
      ++checked;
    }
    if (s == "auxDrawStrW") {
      EXPECT_STREQ(f.reported, "auxDrawStr");
      ++checked;
    }
    if (s == "auxSolidTeapot" || s == "glVertex3f") {
      EXPECT_EQ(s, f.reported);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6);
}

TEST(TraceWrapList, ThisBinaryExportsEveryGlAndGluWrapper) {
  // Linked without glgrade_rt_trace_aux, so exactly the aux wrappers are missing.
  std::set<std::string> aux;
  for (const auto& f : kFunctions) {
    if (f.lib == Lib::kAux) aux.insert(f.symbol);
  }
  std::vector<std::string> missing = unexported_wrappers();
  EXPECT_EQ(std::set<std::string>(missing.begin(), missing.end()), aux);
  EXPECT_GT(aux.size(), 40u);
}

}  // namespace
}  // namespace glgrade::trace::testing
