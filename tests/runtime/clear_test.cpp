// glClear in a window without AUX_ALPHA (window.cpp, rt::clear): the runtime clears all four
// channels with alpha 1 instead of clearing under the alpha mask it keeps. What the program can
// see must be as if GL had cleared under the mask: the pixels, the alpha (read by blending),
// its clear colour and mask, its display lists, and a mask of its own.
#include <gtest/gtest.h>

#include "harness.h"

namespace glgrade::testing {
namespace {

using nlohmann::json;

const json kOneCapture = json::parse(R"({"steps": [{"capture": "c"}]})");

RunOut run_display(const std::string& globals, const std::string& display,
                   const std::string& setup = "") {
  Program p;
  p.files["clear.c"] = aux_program(globals, display, setup);
  p.script = kOneCapture;
  RunOut r = run(p);
  EXPECT_EQ(r.run["outcome"], "finished") << r.run.dump(1);
  return r;
}

TEST(ClearTest, AClearLeavesTheProgramsClearColourAndColourMaskAsItSetThem) {
  RunOut r = run_display(
      "static int shown = 0;\n",
      "GLfloat c[4]; GLboolean m[4];"
      " glClearColor(0.2f, 0.4f, 0.6f, 0.25f); glClear(GL_COLOR_BUFFER_BIT);"
      " glGetFloatv(GL_COLOR_CLEAR_VALUE, c); glGetBooleanv(GL_COLOR_WRITEMASK, m);"
      " if (!shown++) printf(\"%.2f %.2f %.2f %.2f / %d %d %d %d\\n\", c[0], c[1], c[2], c[3],"
      " m[0], m[1], m[2], m[3]); glFlush();");
  // The alpha write stays masked, as it was before the clear (keep_alpha_at_one).
  EXPECT_EQ(r.run["stdout"], "0.20 0.40 0.60 0.25 / 1 1 1 0\n");
  EXPECT_EQ(r.frames.at("c").at(10, 10), (std::array<int, 3>{51, 102, 153}));
}

TEST(ClearTest, DestinationAlphaIsOneAfterAClearWhoseColourHasAlphaZero) {
  // GL_DST_ALPHA scales the white square (aux's projection is the window in pixels) by the
  // window's alpha: 1 (white) in a window without alpha bits, whatever alpha the clear colour
  // had; a cleared alpha of 0 would leave black.
  RunOut r = run_display(
      "",
      "glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT);"
      " glEnable(GL_BLEND); glBlendFunc(GL_DST_ALPHA, GL_ZERO); glColor4f(1, 1, 1, 0.5f);"
      " glRectf(50, 50, 150, 150); glDisable(GL_BLEND); glFlush();");
  EXPECT_EQ(r.frames.at("c").at(100, 100), (std::array<int, 3>{255, 255, 255}));
  EXPECT_EQ(r.frames.at("c").at(5, 5), (std::array<int, 3>{0, 0, 0}));
}

TEST(ClearTest, AProgramsOwnColourMaskStillLimitsWhatAClearWrites) {
  RunOut r = run_display(
      "",
      "glClearColor(1, 1, 1, 1); glClear(GL_COLOR_BUFFER_BIT);"
      " glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE); glClearColor(0, 0, 0, 0);"
      " glClear(GL_COLOR_BUFFER_BIT); glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE); glFlush();");
  EXPECT_EQ(r.frames.at("c").at(10, 10), (std::array<int, 3>{0, 255, 0}));
}

TEST(ClearTest, AClearInADisplayListUsesTheClearColourOfWhenTheListIsCalled) {
  // Compiled (and executed) with red, called with blue: the list holds the clear, not the colour
  // or mask the runtime would set around it, so the blue clear colour stays after the call.
  RunOut r = run_display(
      "static GLuint list = 0;\n",
      "GLfloat c[4];"
      " if (!list) { list = glGenLists(1); glClearColor(1, 0, 0, 1);"
      " glNewList(list, GL_COMPILE_AND_EXECUTE); glClear(GL_COLOR_BUFFER_BIT); glEndList(); }"
      " glClearColor(0, 0, 1, 1); glCallList(list); glGetFloatv(GL_COLOR_CLEAR_VALUE, c);"
      " if (c[2] != 1 || c[0] != 0) printf(\"clear colour changed by the list\\n\"); glFlush();");
  EXPECT_EQ(r.frames.at("c").at(10, 10), (std::array<int, 3>{0, 0, 255}));
  EXPECT_EQ(r.run["stdout"], "");
}

TEST(ClearTest, AClearBetweenBeginAndEndIsGLsErrorAndClearsNothing) {
  RunOut r = run_display(
      "static int shown = 0;\n",
      "glClearColor(0, 1, 0, 1); glClear(GL_COLOR_BUFFER_BIT); glClearColor(1, 0, 0, 1);"
      " glBegin(GL_POINTS); glClear(GL_COLOR_BUFFER_BIT); glEnd();"
      " { GLenum e = glGetError(); if (!shown++) printf(\"%#x %#x\\n\", e, glGetError()); }"
      " glFlush();");
  EXPECT_EQ(r.run["stdout"], "0x502 0\n");  // GL_INVALID_OPERATION, once
  EXPECT_EQ(r.frames.at("c").at(10, 10), (std::array<int, 3>{0, 255, 0}));
}

}  // namespace
}  // namespace glgrade::testing
