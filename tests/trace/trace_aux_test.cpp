// The aux wrappers (glgrade_rt_trace_aux) forward to the aux runtime and report the A/W variants
// under the names students write; here the runtime is a test-only stand-in.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "fake_aux_runtime.h"
#include "student_so.h"
#include "trace.h"
#include "trace_wrap_aux.h"

namespace glgrade::trace::testing {
namespace {

using nlohmann::json;

class AuxTrace : public ::testing::Test {
 protected:
  void SetUp() override {
    reset();
    g_aux_last.clear();
  }
};

TEST_F(AuxTrace, EveryWrapperIsExportedWhenAuxIsLinked) {
  EXPECT_EQ(unexported_wrappers(), std::vector<std::string>{});
}

TEST_F(AuxTrace, ForwardsArgumentsAndCounts) {
  __wrap_auxSolidTeapot(2.5);
  EXPECT_EQ(g_aux_last, "auxSolidTeapot");
  EXPECT_EQ(g_aux_arg, 2.5);
  __wrap_auxWireBox(1.25, 2, 3);
  EXPECT_EQ(g_aux_last, "auxWireBox");
  EXPECT_EQ(g_aux_arg, 1.25);
  EXPECT_EQ(calls_json(), (json{{"auxSolidTeapot", 1}, {"auxWireBox", 1}}));
}

TEST_F(AuxTrace, ReturnsWhatTheRuntimeReturns) {
  EXPECT_EQ(__wrap_auxDIBImageLoadA("x.bmp"), &g_aux_image);
  EXPECT_EQ(g_aux_last, "auxDIBImageLoadA");
  EXPECT_EQ(__wrap_auxInitWindowA("t"), 1u);
}

TEST_F(AuxTrace, AlternativesAreCountedUnderTheMacroName) {
  __wrap_auxInitWindowA("a");
  __wrap_auxInitWindowW(L"w");
  __wrap_auxDIBImageLoadA("x.bmp");
  __wrap_auxDrawStrW(L"s");
  EXPECT_EQ(calls_json(), (json{{"auxDIBImageLoad", 1}, {"auxDrawStr", 1}, {"auxInitWindow", 2}}));
}

TEST_F(AuxTrace, StudentSoCallingAuxIsTracedThroughTheMacros) {
  StudentSo so = compile_student_so(R"(
#include <GL/glaux.h>
void student_main(void) {
  auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
  auxInitWindow("lab");
  auxSolidTeapot(0.75);
  auxWireCube(1.0);
  auxWireCube(2.0);
}
)",
                                    /*wrap=*/true, {std::string("-I") + GLGRADE_TEST_INCLUDE_DIR});
  ASSERT_FALSE(so.path.empty()) << so.log;
  void* h = dlopen(so.path.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(h, nullptr) << dlerror();
  std::filesystem::remove_all(std::filesystem::path(so.path).parent_path());
  auto student_main = reinterpret_cast<void (*)()>(dlsym(h, "student_main"));
  ASSERT_NE(student_main, nullptr);
  student_main();
  dlclose(h);
  EXPECT_EQ(g_aux_last, "auxWireCube");
  EXPECT_EQ(g_aux_arg, 2.0);
  EXPECT_EQ(calls_json(), (json{{"auxInitDisplayMode", 1},
                                {"auxInitWindow", 1},
                                {"auxSolidTeapot", 1},
                                {"auxWireCube", 2}}));
}

}  // namespace
}  // namespace glgrade::trace::testing
