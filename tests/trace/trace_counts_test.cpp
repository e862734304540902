// The wrappers count the student's calls, record glBegin modes, and signal presents on flush.
#include <gtest/gtest.h>

#include "flush_hook.h"
#include "osmesa_fixture.h"
#include "trace.h"
#include "trace_wrap_gl.h"

namespace glgrade::trace::testing {
namespace {

using nlohmann::json;
using TraceCounts = OSMesaTest;

TEST_F(TraceCounts, NothingCalledGivesEmptyObjects) {
  EXPECT_EQ(calls_json(), json::object());
  EXPECT_EQ(begin_modes_json(), json::object());
}

TEST_F(TraceCounts, CountsEachCallAndOnlyCalledFunctions) {
  __wrap_glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) __wrap_glVertex3f(0.f, 0.f, 0.f);
  __wrap_glEnd();
  __wrap_glBegin(GL_QUADS);
  __wrap_glEnd();
  EXPECT_EQ(calls_json(), (json{{"glBegin", 2}, {"glEnd", 2}, {"glVertex3f", 4}}));
  EXPECT_EQ(calls_json().dump(), R"({"glBegin":2,"glEnd":2,"glVertex3f":4})");
}

TEST_F(TraceCounts, CallsAreForwardedToRealGl) {
  __wrap_glEnable(GL_DEPTH_TEST);
  EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
  __wrap_glDisable(GL_DEPTH_TEST);
  EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
  // A value-returning wrapper returns the real function's result.
  __wrap_glBegin(GL_POINTS);
  __wrap_glEnable(GL_LIGHTING);  // invalid inside glBegin/glEnd
  __wrap_glEnd();
  EXPECT_EQ(__wrap_glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(__wrap_glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(TraceCounts, UnwrappedCallsAreNotCounted) {
  // What the runtime or GLU call internally goes straight to GL, so it must not show up.
  glBegin(GL_TRIANGLES);
  glEnd();
  GLUquadric* q = gluNewQuadric();
  gluSphere(q, 1.0, 8, 8);
  gluDeleteQuadric(q);
  EXPECT_EQ(calls_json(), json::object());
  EXPECT_EQ(begin_modes_json(), json::object());
}

TEST_F(TraceCounts, GluCallsAreCountedButTheirInternalGlCallsAreNot) {
  GLUquadric* q = __wrap_gluNewQuadric();
  __wrap_gluSphere(q, 1.0, 8, 8);
  __wrap_gluDeleteQuadric(q);
  EXPECT_EQ(calls_json(), (json{{"gluDeleteQuadric", 1}, {"gluNewQuadric", 1}, {"gluSphere", 1}}));
  EXPECT_EQ(begin_modes_json(), json::object());
}

TEST_F(TraceCounts, QuadricsAreRecordedWithTheirShape) {
  // Lab 4: the same gluCylinder call is a cube, a prism or a cylinder by its slices.
  GLUquadric* q = __wrap_gluNewQuadric();
  __wrap_gluCylinder(q, 35, 35, 49.5, 4, 1);
  __wrap_gluCylinder(q, 35, 35, 50, 6, 1);
  __wrap_gluCylinder(q, 35, 35, 49.5, 4, 1);
  __wrap_gluSphere(q, 20, 16, 12);
  __wrap_gluDisk(q, 0, 35, 5, 1);
  __wrap_gluPartialDisk(q, 12, 35, 20, 3, 0, 120);
  __wrap_gluDeleteQuadric(q);
  EXPECT_EQ(quadrics_json(),
            (json{{{"call", "gluCylinder"}, {"base", 35.0}, {"top", 35.0}, {"height", 49.5},
                   {"slices", 4}, {"stacks", 1}, {"count", 2}},
                  {{"call", "gluCylinder"}, {"base", 35.0}, {"top", 35.0}, {"height", 50.0},
                   {"slices", 6}, {"stacks", 1}, {"count", 1}},
                  {{"call", "gluSphere"}, {"radius", 20.0}, {"slices", 16}, {"stacks", 12},
                   {"count", 1}},
                  {{"call", "gluDisk"}, {"inner", 0.0}, {"outer", 35.0}, {"slices", 5},
                   {"loops", 1}, {"count", 1}},
                  {{"call", "gluPartialDisk"}, {"inner", 12.0}, {"outer", 35.0}, {"slices", 20},
                   {"loops", 3}, {"start", 0.0}, {"sweep", 120.0}, {"count", 1}}}));
  EXPECT_EQ(summary_json()["quadrics"], quadrics_json());
  EXPECT_FALSE(summary_json().contains("quadrics_truncated"));
  EXPECT_EQ(calls_json()["gluCylinder"], 3);
}

TEST_F(TraceCounts, QuadricsPastTheLimitAreFlaggedNotListed) {
  GLUquadric* q = __wrap_gluNewQuadric();
  for (int i = 1; i <= 64; ++i) __wrap_gluDisk(q, 0, i, 8, 1);
  EXPECT_FALSE(summary_json().contains("quadrics_truncated"));
  __wrap_gluDisk(q, 0, 65, 8, 1);
  __wrap_gluDisk(q, 0, 1, 8, 1);  // a shape already listed is still counted
  __wrap_gluDeleteQuadric(q);
  const json s = summary_json();
  EXPECT_EQ(s["quadrics"].size(), 64u);
  EXPECT_EQ(s["quadrics"][0]["count"], 2);
  EXPECT_EQ(s["quadrics_truncated"], true);
  reset();
  EXPECT_EQ(quadrics_json(), json::array());
  EXPECT_FALSE(summary_json().contains("quadrics_truncated"));
}

TEST_F(TraceCounts, BeginModesAreRecordedByName) {
  const GLenum modes[] = {GL_POINTS,     GL_LINES,          GL_LINE_LOOP,    GL_LINE_STRIP,
                          GL_TRIANGLES,  GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
                          GL_QUAD_STRIP, GL_POLYGON};
  for (GLenum m : modes) {
    __wrap_glBegin(m);
    __wrap_glEnd();
  }
  __wrap_glBegin(GL_QUADS);
  __wrap_glEnd();
  EXPECT_EQ(begin_modes_json(), (json{{"GL_POINTS", 1},
                                      {"GL_LINES", 1},
                                      {"GL_LINE_LOOP", 1},
                                      {"GL_LINE_STRIP", 1},
                                      {"GL_TRIANGLES", 1},
                                      {"GL_TRIANGLE_STRIP", 1},
                                      {"GL_TRIANGLE_FAN", 1},
                                      {"GL_QUADS", 2},
                                      {"GL_QUAD_STRIP", 1},
                                      {"GL_POLYGON", 1}}));
  EXPECT_EQ(calls_json()["glBegin"], 11);
}

TEST_F(TraceCounts, InvalidBeginModeIsRecordedAsHex) {
  __wrap_glBegin(GL_ACCUM);  // not a primitive mode at all
  __wrap_glBegin(GL_TRIANGLES + 0x1000);
  EXPECT_EQ(begin_modes_json(), (json{{"0x0100", 1}, {"0x1004", 1}}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST_F(TraceCounts, ModesBeyondGlPolygonAreRecordedAsHex) {
  // GL_LINES_ADJACENCY (0x000A) is valid for GL but not one of the ten fixed-function modes.
  __wrap_glBegin(0x000A);
  __wrap_glEnd();
  EXPECT_EQ(begin_modes_json(), (json{{"0x000A", 1}}));
}

TEST_F(TraceCounts, FlushAndFinishForwardThenNotifyTheRuntime) {
  g_flushes.clear();
  __wrap_glFlush();
  __wrap_glFinish();
  __wrap_glFlush();
  EXPECT_EQ(g_flushes, (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(calls_json(), (json{{"glFinish", 1}, {"glFlush", 2}}));
}

TEST_F(TraceCounts, UnwrappedFlushDoesNotNotifyTheRuntime) {
  g_flushes.clear();
  glFlush();
  glFinish();
  EXPECT_TRUE(g_flushes.empty());
}

TEST_F(TraceCounts, ResetClearsCallsAndModes) {
  __wrap_glBegin(GL_LINES);
  __wrap_glBegin(42);
  __wrap_glEnd();
  ASSERT_FALSE(calls_json().empty());
  reset();
  EXPECT_EQ(calls_json(), json::object());
  EXPECT_EQ(begin_modes_json(), json::object());
}

}  // namespace
}  // namespace glgrade::trace::testing
