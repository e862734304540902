// auxCreateFont / auxDrawStr: real glyphs at the raster position, advancing it; cp1250 bytes
// and wide strings; pixel-store state neither trusted nor disturbed; lists in the program's.
#include <GL/glaux.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "font/rt_font.h"
#include "gl_fixture.h"
#include "test_log.h"

namespace {

class FontTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    PixelView();
  }
  // Window-pixel coordinates, raster colour white, raster position at (10, 60).
  void PixelView() {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kSize, 0, kSize, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 1);
    glRasterPos2i(10, 60);
  }
  void Redo() {
    Clear();
    PixelView();
  }
  float RasterX() {
    GLfloat pos[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
    return pos[0];
  }
};

TEST_F(FontTest, StringDrawsRightOfTheRasterPositionAndAdvancesIt) {
  auxDrawStrA("A");
  const PixelBox b = LitBounds();
  ASSERT_GT(LitCount(), 10);
  EXPECT_GE(b.x0, 9);
  EXPECT_LT(b.x1, 10 + 16);
  // Capitals stand on the baseline and are 8-12 px tall at the system font's size.
  EXPECT_GE(b.y0, 59);
  EXPECT_LE(b.y0, 61);
  EXPECT_GE(b.height(), 8);
  EXPECT_LE(b.height(), 12);
  EXPECT_GT(RasterX(), 10 + 5);
  EXPECT_LT(RasterX(), 10 + 14);
}

TEST_F(FontTest, RasterPositionIsOnTheBaseline) {
  auxDrawStrA("p");  // a descender reaches below the baseline, the bowl sits on it
  const PixelBox b = LitBounds();
  EXPECT_LE(b.y0, 58);
  EXPECT_GE(b.y1, 65);
  int bowl_bottom = kSize;
  for (int y = 0; y < kSize; y++)
    for (int x = b.x0 + 3; x <= b.x1; x++)
      if (Lit(x, y)) bowl_bottom = std::min(bowl_bottom, y);
  EXPECT_GE(bowl_bottom, 59);
  EXPECT_LE(bowl_bottom, 61);
}

TEST_F(FontTest, LongerStringIsWider) {
  auxDrawStrA("A");
  const PixelBox a = LitBounds();
  const float after_a = RasterX();
  Redo();
  auxDrawStrA("Ab");
  const PixelBox ab = LitBounds();
  EXPECT_GT(ab.x1, a.x1 + 4);
  EXPECT_GT(RasterX(), after_a + 4);
  EXPECT_EQ(ab.x0, a.x0);
}

TEST_F(FontTest, DrawsInTheRasterColour) {
  glColor3f(1, 0, 0);
  glRasterPos2i(10, 60);
  auxDrawStrA("H");
  bool red = false, other = false;
  for (int y = 0; y < kSize; y++)
    for (int x = 0; x < kSize; x++) {
      const uint8_t* p = Pixel(x, y);
      if (p[0] > 200 && p[1] < 20 && p[2] < 20) red = true;
      if (p[1] > 20 || p[2] > 20) other = true;
    }
  EXPECT_TRUE(red);
  EXPECT_FALSE(other);
}

TEST_F(FontTest, Cp1250BreveADiffersFromPlainA) {
  auxDrawStrA("a");
  const auto plain = Snapshot();
  const PixelBox pb = LitBounds();
  Redo();
  auxDrawStrA("\xE3");  // cp1250 ă
  const auto breve = Snapshot();
  const PixelBox bb = LitBounds();
  EXPECT_NE(breve, plain);
  EXPECT_GT(bb.y1, pb.y1 + 1) << "the breve sits above the a";
  EXPECT_EQ(bb.y0, pb.y0);
}

TEST_F(FontTest, WideStringUsesTheSameGlyphs) {
  auxDrawStrA("Ab\xE3\xBA");  // A b ă ş in cp1250
  const auto narrow = Snapshot();
  // Two empty frames would be equal too: four glyphs were drawn, side by side.
  ASSERT_GT(LitCount(), 60);
  EXPECT_GT(LitBounds().x1 - LitBounds().x0, 4 * 5);
  Redo();
  auxDrawStrW(L"Ab\x0103\x015F");
  EXPECT_EQ(Snapshot(), narrow);
}

TEST_F(FontTest, WideCharOutsideCp1250StillDraws) {
  // What a missing glyph would draw instead: the font's .notdef box (a private-use code point
  // no font has) and a question mark.
  auxDrawStrW(L"\xE000");
  const auto notdef = Snapshot();
  Redo();
  auxDrawStrA("?");
  const auto question = Snapshot();
  Redo();
  auxDrawStrA("s");
  const PixelBox s = LitBounds();
  Redo();
  auxDrawStrW(L"\x0219");  // ș with comma below, not in cp1250
  const auto comma_s = Snapshot();
  const PixelBox b = LitBounds();
  EXPECT_GT(LitCount(), 10);
  EXPECT_NE(comma_s, notdef);
  EXPECT_NE(comma_s, question);
  // An s on the baseline with a comma below it.
  EXPECT_EQ(b.y1, s.y1);
  EXPECT_LT(b.y0, s.y0 - 1) << "no comma below the s";
  const float x = RasterX();
  EXPECT_GT(x, 10 + 3);
  Redo();
  auxDrawStrW(L"\x0219");  // now from its cached list: the same
  EXPECT_EQ(Snapshot(), comma_s);
  EXPECT_FLOAT_EQ(RasterX(), x);
}

TEST_F(FontTest, CreateFontReservesListsWithoutTakingProgramNames) {
  const GLuint mine = glGenLists(1);
  glNewList(mine, GL_COMPILE);
  glEndList();
  auxCreateFont();
  const GLuint next = glGenLists(1);
  EXPECT_EQ(next, mine + 1 + 256);
  auxDrawStrA("A");  // uses the font made above, no new lists
  EXPECT_GT(LitCount(), 10);
  EXPECT_EQ(glGenLists(1), next + 1);
}

TEST_F(FontTest, ProgramPixelStoreStateNeitherBreaksNorIsChanged) {
  auxDrawStrA("Ag");
  const auto normal = Snapshot();
  ASSERT_GT(LitCount(), 30) << "two glyphs drawn";
  glgrade_rt_font_reset();  // rebuild the lists under hostile unpack state
  Redo();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
  auxDrawStrA("Ag");
  EXPECT_EQ(Snapshot(), normal);
  GLint align = 0, lsb = 0, row = 0;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
  glGetIntegerv(GL_UNPACK_LSB_FIRST, &lsb);
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row);
  EXPECT_EQ(align, 8);
  EXPECT_EQ(lsb, GL_TRUE);
  EXPECT_EQ(row, 3);
}

TEST_F(FontTest, StringInsideProgramListReplaysLater) {
  auxDrawStrA("Hi");
  const auto direct = Snapshot();
  ASSERT_GT(LitCount(), 20) << "two glyphs drawn";
  glgrade_rt_font_reset();  // the font does not exist yet when the program's list is compiled
  Redo();
  const GLuint mine = glGenLists(1);
  glNewList(mine, GL_COMPILE);
  auxDrawStrA("Hi");
  glEndList();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(LitCount(), 0);
  glRasterPos2i(10, 60);
  glCallList(mine);
  EXPECT_EQ(Snapshot(), direct);
}

TEST_F(FontTest, MissingFontDrawsNothingAndSaysWhy) {
  setenv("GLGRADE_FONT", "/nonexistent/font.ttf", 1);
  glgrade_rt_font_reset();
  auxDrawStrA("A");
  unsetenv("GLGRADE_FONT");
  EXPECT_EQ(LitCount(), 0);
  EXPECT_TRUE(LogMentions("/nonexistent/font.ttf"));
  glgrade_rt_font_reset();
  auxDrawStrA("A");
  EXPECT_GT(LitCount(), 10);
}

TEST_F(FontTest, GlgradeFontSelectsAnotherFont) {
  auxDrawStrA("iiii");
  const float sans = RasterX();
  // The monospaced face of the default font's family, beside it.
  std::string mono = GLGRADE_DEFAULT_FONT;
  mono.replace(mono.rfind(".ttf"), 4, "Mono.ttf");
  setenv("GLGRADE_FONT", mono.c_str(), 1);
  glgrade_rt_font_reset();
  Redo();
  auxDrawStrA("iiii");
  unsetenv("GLGRADE_FONT");
  glgrade_rt_font_reset();
  EXPECT_GT(RasterX(), sans + 4) << "monospaced i's are wider";
}

}  // namespace
