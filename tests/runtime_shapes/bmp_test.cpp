// auxDIBImageLoad: texels come out RGB, bottom row first, for every layout we accept; broken or
// hostile files give NULL and a logged reason, never a crash or an over-read.
#include <GL/glaux.h>

#include <cstring>

#include "image_files.h"
#include "test_log.h"

namespace {

class BmpTest : public TempDirTest {
 protected:
  // Loads `spec` and checks every texel against TestTexel.
  void ExpectLoadsRightWayUp(const BmpSpec& spec) {
    WriteFile("t.bmp", MakeBmp(spec));
    AUX_RGBImageRec* rec = auxDIBImageLoadA("t.bmp");
    ASSERT_NE(rec, nullptr) << (CapturedLog().empty() ? "" : CapturedLog().back());
    EXPECT_EQ(rec->sizeX, spec.width);
    EXPECT_EQ(rec->sizeY, spec.height);
    // data[0..2] is the bottom-left texel, as glTexImage2D wants.
    EXPECT_EQ(TexelOf(rec, 0, 0), TestTexel(0, 0));
    for (int y = 0; y < spec.height; y++)
      for (int x = 0; x < spec.width; x++)
        EXPECT_EQ(TexelOf(rec, x, y), TestTexel(x, y)) << "texel " << x << "," << y;
    FreeRecord(rec);
  }

  AUX_RGBImageRec* LoadBytes(const std::vector<uint8_t>& bytes) {
    WriteFile("bad.bmp", bytes);
    return auxDIBImageLoadA("bad.bmp");
  }
};

void Set32(std::vector<uint8_t>* f, size_t at, uint32_t v) {
  for (int i = 0; i < 4; i++) (*f)[at + i] = (v >> (8 * i)) & 0xFF;
}

TEST_F(BmpTest, TwentyFourBitBottomUpLoadsRightWayUp) {
  ExpectLoadsRightWayUp({4, 2, 24});
}

TEST_F(BmpTest, TwentyFourBitWithRowPaddingLoads) {
  ExpectLoadsRightWayUp({3, 3, 24});
}

TEST_F(BmpTest, EightBitPalettizedLoads) {
  ExpectLoadsRightWayUp({4, 2, 8});
}

TEST_F(BmpTest, ThirtyTwoBitLoads) {
  ExpectLoadsRightWayUp({4, 2, 32});
}

TEST_F(BmpTest, TopDownBitmapIsFlippedToBottomUp) {
  ExpectLoadsRightWayUp({4, 2, 24, /*top_down=*/true});
  ExpectLoadsRightWayUp({3, 2, 8, /*top_down=*/true});
}

TEST_F(BmpTest, V4AndV5HeadersLoad) {
  ExpectLoadsRightWayUp({4, 2, 24, false, 108});
  ExpectLoadsRightWayUp({4, 2, 32, true, 124});
}

TEST_F(BmpTest, SixteenBitBitfieldsFollowTheirMasks) {
  // 2x1, RGB 565 through BI_BITFIELDS masks after a 40-byte header.
  std::vector<uint8_t> f = MakeBmp({2, 1, 24});
  f.resize(14 + 40);
  Set32(&f, 10, 14 + 40 + 12);
  f[28] = 16;
  Set32(&f, 30, 3);
  for (uint32_t m : {0xF800u, 0x07E0u, 0x001Fu})
    for (int i = 0; i < 4; i++) f.push_back((m >> (8 * i)) & 0xFF);
  for (uint16_t px : {uint16_t{0xF800}, uint16_t{0x07FF}}) {  // red, then cyan
    f.push_back(px & 0xFF);
    f.push_back(px >> 8);
  }
  AUX_RGBImageRec* rec = LoadBytes(f);
  ASSERT_NE(rec, nullptr) << CapturedLog().back();
  EXPECT_EQ(TexelOf(rec, 0, 0), (Rgb{255, 0, 0}));
  EXPECT_EQ(TexelOf(rec, 1, 0), (Rgb{0, 255, 255}));
  FreeRecord(rec);
}

TEST_F(BmpTest, Rle8Decodes) {
  // 4x2, palette {black, red, green}: bottom row "red red green red" as an absolute run and
  // an encoded one; top row "green", then an early end of line (the rest stays index 0).
  std::vector<uint8_t> f = MakeBmp({4, 2, 8});
  f.resize(14 + 40);
  Set32(&f, 30, 1);  // BI_RLE8
  Set32(&f, 46, 3);
  f.insert(f.end(), {0, 0, 0, 0, 0, 0, 255, 0, 0, 255, 0, 0});
  Set32(&f, 10, static_cast<uint32_t>(f.size()));
  f.insert(f.end(), {0, 3, 1, 1, 2, 0, /*absolute, padded*/ 1, 1, /*run*/ 0, 0, /*eol*/
                     1, 2, 0, 0, 0, 1 /*end of bitmap*/});
  AUX_RGBImageRec* rec = LoadBytes(f);
  ASSERT_NE(rec, nullptr) << CapturedLog().back();
  const Rgb red{255, 0, 0}, green{0, 255, 0}, black{0, 0, 0};
  EXPECT_EQ(TexelOf(rec, 0, 0), red);
  EXPECT_EQ(TexelOf(rec, 1, 0), red);
  EXPECT_EQ(TexelOf(rec, 2, 0), green);
  EXPECT_EQ(TexelOf(rec, 3, 0), red);
  EXPECT_EQ(TexelOf(rec, 0, 1), green);
  EXPECT_EQ(TexelOf(rec, 1, 1), black);
  FreeRecord(rec);
}

TEST_F(BmpTest, TruncatedPixelDataIsRefusedWithReason) {
  std::vector<uint8_t> f = MakeBmp({4, 2, 24});
  f.resize(f.size() - 5);
  EXPECT_EQ(LoadBytes(f), nullptr);
  EXPECT_TRUE(LogMentions("truncated")) << CapturedLog().size();
  // The same file whole loads: the threshold is the data, not the check.
  EXPECT_NE(LoadBytes(MakeBmp({4, 2, 24})), nullptr);
}

TEST_F(BmpTest, TruncatedHeaderIsRefusedWithReason) {
  std::vector<uint8_t> f = MakeBmp({4, 2, 24});
  f.resize(30);
  EXPECT_EQ(LoadBytes(f), nullptr);
  EXPECT_TRUE(LogMentions("truncated BMP header"));
}

TEST_F(BmpTest, NotABmpIsRefusedWithReason) {
  EXPECT_EQ(LoadBytes(std::vector<uint8_t>(100, 'x')), nullptr);
  EXPECT_TRUE(LogMentions("not a BMP"));
  EXPECT_EQ(LoadBytes({}), nullptr);
}

TEST_F(BmpTest, HugeDimensionsAreRefusedBeforeAllocating) {
  std::vector<uint8_t> f = MakeBmp({4, 2, 24});
  Set32(&f, 18, 8193);
  EXPECT_EQ(LoadBytes(f), nullptr);
  EXPECT_TRUE(LogMentions("larger than 8192"));
  Set32(&f, 18, 4);
  Set32(&f, 22, 0x80000000u);  // INT32_MIN rows, top-down
  EXPECT_EQ(LoadBytes(f), nullptr);
  Set32(&f, 22, 0);
  EXPECT_EQ(LoadBytes(f), nullptr);
  EXPECT_TRUE(LogMentions("no pixels"));
}

TEST_F(BmpTest, PixelOffsetPastTheEndIsRefused) {
  std::vector<uint8_t> f = MakeBmp({4, 2, 24});
  Set32(&f, 10, 0xFFFFFFF0u);
  EXPECT_EQ(LoadBytes(f), nullptr);
  EXPECT_TRUE(LogMentions("past the end"));
}

TEST_F(BmpTest, PaletteIndexBeyondThePaletteIsBlackNotAnOverRead) {
  std::vector<uint8_t> f = MakeBmp({4, 2, 8});
  Set32(&f, 46, 2);       // only two colours declared...
  f[f.size() - 4] = 200;  // ...and the top row's first texel uses index 200
  AUX_RGBImageRec* rec = LoadBytes(f);
  ASSERT_NE(rec, nullptr);
  EXPECT_EQ(TexelOf(rec, 0, 1), (Rgb{0, 0, 0}));
  FreeRecord(rec);
}

TEST_F(BmpTest, UnsupportedCompressionIsRefusedWithReason) {
  std::vector<uint8_t> f = MakeBmp({4, 2, 24});
  Set32(&f, 30, 4);  // BI_JPEG
  EXPECT_EQ(LoadBytes(f), nullptr);
  EXPECT_TRUE(LogMentions("JPEG/PNG"));
  Set32(&f, 30, 1);  // RLE8 claimed on a 24-bit image
  EXPECT_EQ(LoadBytes(f), nullptr);
  EXPECT_TRUE(LogMentions("unsupported BMP compression 1"));
}

TEST_F(BmpTest, TruncatedRleIsRefused) {
  std::vector<uint8_t> f = MakeBmp({4, 2, 8});
  f.resize(14 + 40 + 4 * 8);
  Set32(&f, 30, 1);
  Set32(&f, 10, static_cast<uint32_t>(f.size()));
  f.insert(f.end(), {4, 1, 0, 0, 0, 50});  // a row, then an absolute run of 50 with no bytes
  EXPECT_EQ(LoadBytes(f), nullptr);
  EXPECT_TRUE(LogMentions("truncated RLE"));
}

TEST_F(BmpTest, MissingFileReturnsNullWithReason) {
  EXPECT_EQ(auxDIBImageLoadA("nope.bmp"), nullptr);
  ASSERT_FALSE(CapturedLog().empty());
  EXPECT_TRUE(LogMentions("nope.bmp"));
  EXPECT_TRUE(LogMentions("returning NULL"));
  EXPECT_EQ(auxDIBImageLoadA(nullptr), nullptr);
}

TEST_F(BmpTest, LoadedTextureShowsRightWayUpOnScreen) {
  // The point of bottom-up rows: glTexImage2D puts row 0 at t = 0, the bottom of a quad.
  WriteFile("t.bmp", MakeBmp({4, 2, 24}));
  AUX_RGBImageRec* rec = auxDIBImageLoadA("t.bmp");
  ASSERT_NE(rec, nullptr);
  EXPECT_EQ(rec->data[0], TestTexel(0, 0).r);
  EXPECT_EQ(rec->data[1], TestTexel(0, 0).g);
  EXPECT_EQ(rec->data[2], TestTexel(0, 0).b);
  const size_t top_right = (1 * 4 + 3) * 3;
  EXPECT_EQ(rec->data[top_right], TestTexel(3, 1).r);
  FreeRecord(rec);
}

}  // namespace
