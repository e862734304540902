// End to end: a C "student" object linked with the wrap response file, dlopen'ed by a process
// that exports the wrappers (as the runner does), has exactly its own calls counted.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "flush_hook.h"
#include "osmesa_fixture.h"
#include "student_so.h"
#include "trace.h"

namespace glgrade::trace::testing {
namespace {

using nlohmann::json;
using WrappedStudentSo = OSMesaTest;

constexpr const char* kStudentSource = R"(
#include <GL/gl.h>
#include <GL/glu.h>
int student_draw(void) {
  GLUquadric* q = gluNewQuadric();
  glBegin(GL_TRIANGLES);
  glVertex3f(0.f, 0.f, 0.f);
  glVertex3f(1.f, 0.f, 0.f);
  glVertex3f(0.f, 1.f, 0.f);
  glEnd();
  gluSphere(q, 1.0, 12, 12);
  gluDeleteQuadric(q);
  glFlush();
  return glGetError() == GL_NO_ERROR;
}
)";

// Loads the compiled object and calls student_draw; returns its result, or -1 on failure.
int load_and_draw(const StudentSo& so) {
  void* handle = dlopen(so.path.c_str(), RTLD_NOW | RTLD_LOCAL);
  EXPECT_NE(handle, nullptr) << dlerror();
  if (handle == nullptr) return -1;
  std::filesystem::remove_all(std::filesystem::path(so.path).parent_path());
  auto draw = reinterpret_cast<int (*)()>(dlsym(handle, "student_draw"));
  EXPECT_NE(draw, nullptr);
  int ok = draw ? draw() : -1;
  dlclose(handle);
  return ok;
}

TEST_F(WrappedStudentSo, CountsExactlyTheStudentsCalls) {
  StudentSo so = compile_student_so(kStudentSource, /*wrap=*/true);
  ASSERT_FALSE(so.path.empty()) << so.log;
  g_flushes.clear();
  EXPECT_EQ(load_and_draw(so), 1);
  // gluSphere's own glBegin/glNormal/glVertex calls go straight to GL and are not here.
  EXPECT_EQ(calls_json(), (json{{"glBegin", 1},
                                {"glEnd", 1},
                                {"glFlush", 1},
                                {"glGetError", 1},
                                {"glVertex3f", 3},
                                {"gluDeleteQuadric", 1},
                                {"gluNewQuadric", 1},
                                {"gluSphere", 1}}));
  EXPECT_EQ(begin_modes_json(), (json{{"GL_TRIANGLES", 1}}));
  EXPECT_EQ(g_flushes, std::vector<int>{0});
}

TEST_F(WrappedStudentSo, WithoutTheResponseFileNothingIsCounted) {
  // The control: the same object linked without --wrap calls GL directly.
  StudentSo so = compile_student_so(kStudentSource, /*wrap=*/false);
  ASSERT_FALSE(so.path.empty()) << so.log;
  g_flushes.clear();
  EXPECT_EQ(load_and_draw(so), 1);
  EXPECT_EQ(calls_json(), json::object());
  EXPECT_TRUE(g_flushes.empty());
}

TEST_F(WrappedStudentSo, OnlyCalledFunctionsBecomeUndefinedWrapReferences) {
  // lld must not add a __wrap_ reference for every listed name, or a student .so would need
  // the aux wrappers even when it never calls aux.
  StudentSo so = compile_student_so(kStudentSource, /*wrap=*/true);
  ASSERT_FALSE(so.path.empty()) << so.log;
  std::string out;
  ASSERT_EQ(run_command("nm -D --undefined-only " + so.path, &out), 0) << out;
  EXPECT_NE(out.find("__wrap_gluSphere"), std::string::npos) << out;
  EXPECT_EQ(out.find("__wrap_auxSolidTeapot"), std::string::npos) << out;
  EXPECT_EQ(out.find("__wrap_glVertex2f"), std::string::npos) << out;
  EXPECT_EQ(out.find(" glBegin"), std::string::npos) << out;
  std::filesystem::remove_all(std::filesystem::path(so.path).parent_path());
}

}  // namespace
}  // namespace glgrade::trace::testing
