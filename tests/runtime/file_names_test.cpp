// Students' real file names (named on Windows): accepted, staged under a safe name, and shown
// back as the student wrote them in everything they read; dangerous names still refused.
#include <gtest/gtest.h>

#include "harness.h"

namespace glgrade::testing {
namespace {

using nlohmann::json;

// An error both compilers report on its own line (tcc puts a syntax error on the next one).
const char* kBrokenAtLine5 =
    "#include \"glos.h\"\n#include <GL\\glaux.h>\n\nvoid f(void) {\n  int x = nedeclarat;\n}\n"
    "void main(void) {}\n";

std::string green_program(const std::string& before_main, const std::string& in_display = "") {
  return "#include <windows.h>\n#include <GL/glaux.h>\n" + before_main +
         "\nvoid CALLBACK display(void) { glClearColor(0,1,0,1); glClear(GL_COLOR_BUFFER_BIT);" +
         in_display +
         " glFlush(); }\n"
         "void main(void) {\n  auxInitDisplayMode(AUX_SINGLE | AUX_RGB);"
         " auxInitPosition(0, 0, 20, 20);\n  auxInitWindow(\"h\"); auxMainLoop(display);\n}\n";
}

class StudentNameDiagnostics : public ::testing::TestWithParam<build::Compiler> {};

// Both compilers see lab_2_patrat.c; the student reads their own name, with the line.
TEST_P(StudentNameDiagnostics, RomanianNameWithSpacesIsKeptInDiagnosticsAndRunJson) {
  Program p;
  p.files["lab 2 pătrat.c"] = kBrokenAtLine5;
  p.compiler = GetParam();
  RunOut r = run(p);
  ASSERT_EQ(r.run["verdict"], "compile_error") << r.run.dump(1);
  const std::string d = r.run["compile"]["diagnostics"];
  EXPECT_NE(d.find("lab 2 pătrat.c:5:"), std::string::npos) << d;
  EXPECT_EQ(d.find("lab_2_patrat"), std::string::npos) << d;
  EXPECT_EQ(r.run["program"], "lab 2 pătrat.c");
  EXPECT_EQ(r.run["files"], json::array({"lab 2 pătrat.c"}));
  EXPECT_EQ(r.run["file_names"],
            json::array({{{"student", "lab 2 pătrat.c"}, {"staged", "lab_2_patrat.c"}}}));
}

INSTANTIATE_TEST_SUITE_P(BothCompilers, StudentNameDiagnostics,
                         ::testing::Values(build::Compiler::tcc, build::Compiler::gcc),
                         [](const auto& i) { return std::string(build::to_string(i.param)); });

TEST(StudentFileNames, CommaAndCedillaFormsAndUpperCaseExtensionsAreAccepted) {
  for (const char* name : {"Școală ț.C", "Şcoală ţ.C", "PATRAT.C", "Tema1.CPP"}) {
    Program p;
    p.files[name] = green_program("");
    RunOut r = run(p);
    EXPECT_EQ(r.run["verdict"], "ok") << name << ": " << r.run["compile"].dump(1);
    EXPECT_EQ(r.run["program"], name);
    EXPECT_EQ(r.frames.at("initial").at(5, 5), (std::array<int, 3>{0, 255, 0})) << name;
  }
}

// A renamed header is included by the student's spelling; a renamed texture is opened by it.
TEST(StudentFileNames, HeaderAndTextureWithDiacriticsAreFoundByTheStudentsSpelling) {
  const std::string bmp = bmp24(1, 1, std::string("\x00\x00\xff\x00", 4));  // one red texel
  Program p;
  p.files["funcții comune.h"] = "#define TEXTURA \"textură roșie.bmp\"\n";
  p.files["textură roșie.bmp"] = bmp;
  p.files["main.c"] = green_program(
      "#include \"funcții comune.h\"\n#include <stdio.h>\n"
      "static void show(void) { AUX_RGBImageRec* im = auxDIBImageLoad(TEXTURA);\n"
      "  if (im) printf(\"%d %d %d\\n\", im->sizeX, im->data[0], im->data[2]);\n"
      "  else printf(\"null\\n\"); }\n",
      " static int once; if (!once++) show();");
  RunOut r = run(p);
  ASSERT_EQ(r.run["verdict"], "ok") << r.run["compile"].dump(1) << r.run["logs"];
  EXPECT_EQ(r.run["stdout"], "1 255 0\n") << r.run["logs"];
  EXPECT_EQ(r.run["include_fixes"], json::array()) << "the student's spelling was right";
  json students = json::array();
  for (const auto& n : r.run["file_names"]) students.push_back(n["student"]);
  EXPECT_EQ(students, json::array({"funcții comune.h", "main.c", "textură roșie.bmp"}));
}

TEST(StudentFileNames, DangerousNamesAreRefusedSayingWhatToRename) {
  for (const char* name : {"a\\b.c", ".ascuns.c", "tab\there.c", "\xff\xfe.c"}) {
    Program p;
    p.files[name] = green_program("");
    try {
      run(p);
      ADD_FAILURE() << name << " was accepted";
    } catch (const run::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("rename"), std::string::npos) << e.what();
    }
  }
  Program p;
  p.files[std::string(251, 'n') + ".c"] = green_program("");  // 253 bytes: accepted
  EXPECT_EQ(run(p).run["verdict"], "ok");
}

}  // namespace
}  // namespace glgrade::testing
