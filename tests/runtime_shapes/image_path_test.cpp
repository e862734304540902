// Image paths as Windows programs spell them: backslashes, "." prefixes, any letter case,
// cp1250 names, wide strings, and paths on the author's own disk.
#include <GL/glaux.h>

#include "image_files.h"
#include "test_log.h"

namespace {

class ImagePathTest : public TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    WriteFile("Textures/Covor.BMP", MakeBmp({4, 2, 24}));
  }
  bool Loads(const char* path) {
    AUX_RGBImageRec* rec = auxDIBImageLoadA(path);
    const bool ok = rec && TexelOf(rec, 0, 0) == TestTexel(0, 0);
    FreeRecord(rec);
    return ok;
  }
};

TEST_F(ImagePathTest, BackslashesAndDotPrefixWork) {
  EXPECT_TRUE(Loads("Textures\\Covor.BMP"));
  EXPECT_TRUE(Loads(".\\Textures\\Covor.BMP"));
  EXPECT_TRUE(Loads("./Textures/Covor.BMP"));
}

TEST_F(ImagePathTest, EachComponentMatchesInAnyCase) {
  EXPECT_TRUE(Loads("textures\\covor.bmp"));
  EXPECT_TRUE(Loads(".\\TEXTURES\\COVOR.bmp"));
  EXPECT_FALSE(Loads("textures\\covorx.bmp"));
  EXPECT_TRUE(LogMentions("covorx.bmp"));
}

TEST_F(ImagePathTest, ParentFolderComponentsWork) {
  EXPECT_TRUE(Loads("textures\\..\\TEXTURES\\covor.bmp"));
}

TEST_F(ImagePathTest, WideVariantTakesWindowsSpelling) {
  AUX_RGBImageRec* rec = auxDIBImageLoadW(L".\\textures\\COVOR.BMP");
  ASSERT_NE(rec, nullptr);
  FreeRecord(rec);
}

TEST_F(ImagePathTest, Cp1250NameFindsTheUtf8FileInAnyCase) {
  WriteFile(
      "p\xC4\x83"
      "dure.bmp",
      MakeBmp({4, 2, 24}));  // "pădure.bmp" on disk, UTF-8
  EXPECT_TRUE(
      Loads("p\xE3"
            "dure.bmp"));  // cp1250 "pădure.bmp"
  EXPECT_TRUE(
      Loads("P\xC3"
            "DURE.BMP"));  // cp1250 "PĂDURE.BMP"
  EXPECT_TRUE(
      Loads("p\xC4\x83"
            "dure.bmp"));  // a UTF-8 source
  EXPECT_FALSE(Loads("padure.bmp"));
  AUX_RGBImageRec* rec = auxDIBImageLoadW(
      L"P\x0102"
      L"DURE.bmp");
  EXPECT_NE(rec, nullptr);
  FreeRecord(rec);
}

TEST_F(ImagePathTest, DriveLetterPathFallsBackToTheSubmissionWithANote) {
  EXPECT_TRUE(Loads("C:\\Users\\Ion\\Desktop\\lab10\\textures\\covor.bmp"));
  EXPECT_TRUE(LogMentions("not found here"));
  CapturedLog().clear();
  EXPECT_FALSE(Loads("C:\\Users\\Ion\\Desktop\\lab10\\other.bmp"));
  EXPECT_TRUE(LogMentions("returning NULL"));
}

TEST_F(ImagePathTest, FolderIsNotAnImage) {
  EXPECT_FALSE(Loads("textures"));
  EXPECT_TRUE(LogMentions("not a regular file"));
  EXPECT_FALSE(Loads(""));
  EXPECT_TRUE(LogMentions("empty file name"));
}

TEST_F(ImagePathTest, SgiLoaderSharesThePathRules) {
  EXPECT_EQ(auxRGBImageLoadA("textures\\nothing.rgb"), nullptr);
  EXPECT_TRUE(LogMentions("auxRGBImageLoad"));
  EXPECT_TRUE(LogMentions("nothing.rgb"));
}

}  // namespace
