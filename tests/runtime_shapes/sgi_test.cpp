// auxRGBImageLoad: SGI files, verbatim and RLE, grey and RGB(A); rows stay bottom-up.
#include <GL/glaux.h>

#include "image_files.h"
#include "test_log.h"

namespace {

class SgiTest : public TempDirTest {};

void Be16(std::vector<uint8_t>* f, size_t at, uint16_t v) {
  (*f)[at] = v >> 8;
  (*f)[at + 1] = v & 0xFF;
}
void Be32(std::vector<uint8_t>* f, size_t at, uint32_t v) {
  for (int i = 0; i < 4; i++) (*f)[at + i] = (v >> (24 - 8 * i)) & 0xFF;
}

std::vector<uint8_t> Header(int storage, int w, int h, int z) {
  std::vector<uint8_t> f(512, 0);
  Be16(&f, 0, 474);
  f[2] = static_cast<uint8_t>(storage);
  f[3] = 1;
  Be16(&f, 4, z == 1 ? 2 : 3);
  Be16(&f, 6, w);
  Be16(&f, 8, h);
  Be16(&f, 10, z);
  Be32(&f, 12, 0);
  Be32(&f, 16, 255);
  return f;
}

// Channel c of texel (x, y), y from the bottom; z channels.
uint8_t Sample(int x, int y, int c) {
  return static_cast<uint8_t>(10 + 40 * x + 90 * y + 7 * c);
}

// An RLE file whose rows are a literal run of the first two texels and a repeat run of the
// third (width 3 forces both kinds of run).
std::vector<uint8_t> RleFile(int w, int h, int z) {
  std::vector<uint8_t> f = Header(1, w, h, z);
  const size_t tables = 512, rows = static_cast<size_t>(h) * z;
  f.resize(tables + 8 * rows);
  for (int c = 0; c < z; c++)
    for (int y = 0; y < h; y++) {
      const size_t r = static_cast<size_t>(c) * h + y;
      const size_t start = f.size();
      f.insert(f.end(), {0x82, Sample(0, y, c), Sample(1, y, c)});
      f.insert(f.end(), {static_cast<uint8_t>(w - 2), Sample(2, y, c), 0});
      Be32(&f, tables + 4 * r, static_cast<uint32_t>(start));
      Be32(&f, tables + 4 * rows + 4 * r, static_cast<uint32_t>(f.size() - start));
    }
  return f;
}

TEST_F(SgiTest, RleRgbFileLoadsBottomRowFirst) {
  WriteFile("t.rgb", RleFile(4, 2, 3));
  AUX_RGBImageRec* rec = auxRGBImageLoadA("t.rgb");
  ASSERT_NE(rec, nullptr) << CapturedLog().back();
  EXPECT_EQ(rec->sizeX, 4);
  EXPECT_EQ(rec->sizeY, 2);
  EXPECT_EQ(TexelOf(rec, 0, 0), (Rgb{Sample(0, 0, 0), Sample(0, 0, 1), Sample(0, 0, 2)}));
  EXPECT_EQ(TexelOf(rec, 1, 1), (Rgb{Sample(1, 1, 0), Sample(1, 1, 1), Sample(1, 1, 2)}));
  // The repeat run fills the rest of the row with the third texel.
  EXPECT_EQ(TexelOf(rec, 3, 1), (Rgb{Sample(2, 1, 0), Sample(2, 1, 1), Sample(2, 1, 2)}));
  FreeRecord(rec);
}

TEST_F(SgiTest, RleRgbaFileDropsAlpha) {
  WriteFile("t.rgba", RleFile(3, 2, 4));
  AUX_RGBImageRec* rec = auxRGBImageLoadA("t.rgba");
  ASSERT_NE(rec, nullptr);
  EXPECT_EQ(TexelOf(rec, 2, 1), (Rgb{Sample(2, 1, 0), Sample(2, 1, 1), Sample(2, 1, 2)}));
  FreeRecord(rec);
}

TEST_F(SgiTest, VerbatimGreyFileSpreadsToRgb) {
  std::vector<uint8_t> f = Header(0, 3, 2, 1);
  for (int y = 0; y < 2; y++)
    for (int x = 0; x < 3; x++) f.push_back(Sample(x, y, 0));
  WriteFile("t.bw", f);
  AUX_RGBImageRec* rec = auxRGBImageLoadA("t.bw");
  ASSERT_NE(rec, nullptr);
  const uint8_t v = Sample(2, 1, 0);
  EXPECT_EQ(TexelOf(rec, 2, 1), (Rgb{v, v, v}));
  EXPECT_EQ(TexelOf(rec, 0, 0).r, Sample(0, 0, 0));
  FreeRecord(rec);
}

TEST_F(SgiTest, VerbatimRgbIsChannelPlanar) {
  std::vector<uint8_t> f = Header(0, 2, 2, 3);
  for (int c = 0; c < 3; c++)
    for (int y = 0; y < 2; y++)
      for (int x = 0; x < 2; x++) f.push_back(Sample(x, y, c));
  WriteFile("t.rgb", f);
  AUX_RGBImageRec* rec = auxRGBImageLoadA("t.rgb");
  ASSERT_NE(rec, nullptr);
  EXPECT_EQ(TexelOf(rec, 1, 0), (Rgb{Sample(1, 0, 0), Sample(1, 0, 1), Sample(1, 0, 2)}));
  FreeRecord(rec);
  f.pop_back();  // one byte short of the last blue row
  WriteFile("short.rgb", f);
  EXPECT_EQ(auxRGBImageLoadA("short.rgb"), nullptr);
  EXPECT_TRUE(LogMentions("truncated SGI"));
}

TEST_F(SgiTest, RleRowThatOverflowsIsRefused) {
  std::vector<uint8_t> f = RleFile(4, 2, 3);
  Be16(&f, 6, 2);  // claim width 2: the rows decode to 4 pixels
  WriteFile("t.rgb", f);
  EXPECT_EQ(auxRGBImageLoadA("t.rgb"), nullptr);
  EXPECT_TRUE(LogMentions("more than 2 pixels"));
}

TEST_F(SgiTest, RleOffsetOutsideTheFileIsRefused) {
  std::vector<uint8_t> f = RleFile(4, 2, 3);
  Be32(&f, 512 + 4, 0x7FFFFFF0u);
  WriteFile("t.rgb", f);
  EXPECT_EQ(auxRGBImageLoadA("t.rgb"), nullptr);
  EXPECT_TRUE(LogMentions("outside the file"));
}

TEST_F(SgiTest, RleRowWithoutTerminatorPastItsLengthIsRefused) {
  std::vector<uint8_t> f = RleFile(4, 2, 3);
  Be32(&f, 512 + 6 * 4 + 0, 2);  // first row's length cut to 2 bytes: the literal run is cut
  WriteFile("t.rgb", f);
  EXPECT_EQ(auxRGBImageLoadA("t.rgb"), nullptr);
  EXPECT_TRUE(LogMentions("runs past"));
}

TEST_F(SgiTest, BadMagicAndHugeSizesAreRefused) {
  std::vector<uint8_t> f = Header(0, 2, 2, 3);
  f[0] = 0;
  WriteFile("a.rgb", f);
  EXPECT_EQ(auxRGBImageLoadA("a.rgb"), nullptr);
  EXPECT_TRUE(LogMentions("not an SGI"));
  f = Header(0, 9000, 2, 3);
  WriteFile("b.rgb", f);
  EXPECT_EQ(auxRGBImageLoadA("b.rgb"), nullptr);
  EXPECT_TRUE(LogMentions("larger than 8192"));
  WriteFile("c.rgb", std::vector<uint8_t>(100, 0));
  EXPECT_EQ(auxRGBImageLoadA("c.rgb"), nullptr);
}

}  // namespace
