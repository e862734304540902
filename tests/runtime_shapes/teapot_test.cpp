// The Newell teapot: placement (spout +x, lid up), extent, the wire/solid grids, texture
// coordinates and the original's build-once list.
#include <GL/glaux.h>

#include "gl_fixture.h"

namespace {

class TeapotTest : public GlTest {};

// At size 1 the patches span x in [-1.5, 1.717] (handle to spout) and y in [-0.75, 0.825]
// (bottom to lid knob): half of the data's extents, the body centred by the -1.5 shift.
constexpr double kLeft = -1.5, kRight = 1.717, kBottom = -0.75, kTop = 0.825;

// The original enables the two maps, draws, and disables them again: a program's own evaluator
// state is not kept, the grid stays the teapot's (14 solid, 10 wire). Its list replays that.
void ExpectEvaluatorsAsTheTeapotLeavesThem(void (*teapot)(GLdouble), int grid) {
  for (int draw = 0; draw < 2; draw++) {  // built, then replayed
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glMapGrid2f(5, 0.0f, 1.0f, 6, 0.0f, 1.0f);
    teapot(1.0);
    EXPECT_FALSE(glIsEnabled(GL_MAP2_VERTEX_3)) << "draw " << draw;
    EXPECT_FALSE(glIsEnabled(GL_MAP2_TEXTURE_COORD_2)) << "draw " << draw;
    GLint segments[2] = {0, 0};
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, segments);
    EXPECT_EQ(segments[0], grid) << "draw " << draw;
    EXPECT_EQ(segments[1], grid) << "draw " << draw;
  }
}

TEST_F(TeapotTest, SolidTeapotLeavesTheMapsDisabledAndTheGridAt14) {
  ExpectEvaluatorsAsTheTeapotLeavesThem(auxSolidTeapot, 14);
}

TEST_F(TeapotTest, WireTeapotLeavesTheMapsDisabledAndTheGridAt10) {
  ExpectEvaluatorsAsTheTeapotLeavesThem(auxWireTeapot, 10);
}

TEST_F(TeapotTest, SolidTeapotHasTheNewellExtent) {
  auxSolidTeapot(1.0);
  const PixelBox b = LitBounds();
  EXPECT_NEAR(b.x0, (kLeft + 2) * kPixelsPerUnit, 1.5);
  EXPECT_NEAR(b.x1 + 1, (kRight + 2) * kPixelsPerUnit, 1.5);
  EXPECT_NEAR(b.y0, (kBottom + 2) * kPixelsPerUnit, 1.5);
  EXPECT_NEAR(b.y1 + 1, (kTop + 2) * kPixelsPerUnit, 1.5);
}

TEST_F(TeapotTest, SpoutPointsToPlusXAndLidIsOnTop) {
  auxSolidTeapot(1.0);
  EXPECT_TRUE(LitAt(0, 0));
  EXPECT_TRUE(LitAt(1.25, 0.2));    // the spout, up and to the right
  EXPECT_FALSE(LitAt(1.55, -0.4));  // nothing low on the spout side
  EXPECT_TRUE(LitAt(-1.35, 0.2));   // the handle on the left
  EXPECT_FALSE(LitAt(-1.0, 0.75));  // the lid is narrow: nothing up at the shoulders
  EXPECT_TRUE(LitAt(0, 0.78));      // the knob
  // Coverage of the body: a 2.2 x 1.5 silhouette plus spout and handle.
  const double area = LitCount() / (kPixelsPerUnit * kPixelsPerUnit);
  EXPECT_GT(area, 2.6);
  EXPECT_LT(area, 3.6);
}

// Zooms the view onto the body, where a 10x10 grid per patch leaves visible gaps.
void ZoomOnBody() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -10, 10);
  glMatrixMode(GL_MODELVIEW);
}

TEST_F(TeapotTest, WireTeapotIsLinesOfTheSameExtent) {
  auxSolidTeapot(1.0);
  const PixelBox sb = LitBounds();
  Clear();
  auxWireTeapot(1.0);
  const PixelBox wb = LitBounds();
  EXPECT_NEAR(wb.x0, sb.x0, 1.5);
  EXPECT_NEAR(wb.x1, sb.x1, 1.5);
  EXPECT_NEAR(wb.y1, sb.y1, 1.5);
  Clear();
  ZoomOnBody();
  auxSolidTeapot(1.0);
  const int solid = LitCount();
  Clear();
  ZoomOnBody();
  auxWireTeapot(1.0);
  EXPECT_GT(LitCount(), solid / 10);
  EXPECT_LT(LitCount(), solid * 0.7);
}

TEST_F(TeapotTest, LaterSizeDrawsTheFirstSizeAgain) {
  auxSolidTeapot(1.0);
  const auto first = Snapshot();
  Clear();
  auxSolidTeapot(0.5);
  EXPECT_EQ(Snapshot(), first) << "the original builds the teapot list once";
  // The wire teapot has its own list, at its own first size.
  Clear();
  auxWireTeapot(0.5);
  EXPECT_LT(LitBounds().width(), 0.6 * (kRight - kLeft) * kPixelsPerUnit);
}

TEST_F(TeapotTest, SizeScalesTheFirstTeapot) {
  auxSolidTeapot(0.5);
  EXPECT_NEAR(LitBounds().width(), 0.5 * (kRight - kLeft) * kPixelsPerUnit, 1.5);
}

TEST_F(TeapotTest, TextureCoordinatesSpanEachPatch) {
  // A 2x1 texture, left half black, right half white: texture s runs across each patch, so
  // with GL_REPLACE both colours appear on the teapot.
  const GLubyte texels[2][3] = {{0, 0, 0}, {255, 255, 255}};
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  auxSolidTeapot(1.0);
  glFinish();
  int black = 0, white = 0;
  for (int y = 0; y < kSize; y++)
    for (int x = 0; x < kSize; x++) {
      const uint8_t* p = Pixel(x, y);
      black += p[0] < 20 && p[2] < 20;
      white += p[0] > 235 && p[2] > 235;
    }
  EXPECT_GT(black, 300);
  EXPECT_GT(white, 300);
}

}  // namespace
