// run::keep_png: a frame whose pixels a known PNG already holds (the reference's, in a grade) is
// linked from it instead of encoded; anything else is encoded, and a link left at the path is
// replaced, never written through.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "harness.h"
#include "harness/compare/image_io.h"
#include "run/image_file.h"

namespace glgrade::run {
namespace {
namespace fs = std::filesystem;

using testing::read_bytes;

struct Dir : testing::ScratchDir {
  Dir() : ScratchDir("keep-png") {}
};

void write(const std::string& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

ino_t inode(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

std::vector<uint8_t> pixels(int w, int h, uint8_t v) {
  std::vector<uint8_t> px(static_cast<size_t>(w) * h * 4, v);
  for (size_t i = 3; i < px.size(); i += 4) px[i] = 255;
  return px;
}

TEST(KeepPng, AFrameWithAKnownPngsPixelsIsLinkedFromItNotEncoded) {
  Dir d;
  const std::vector<uint8_t> px = pixels(3, 2, 40);
  const std::string sha = sha256_hex(px);
  write(d.path + "/known.png", "the reference's file");  // what was linked shows in the bytes
  const KnownPngs known = {{frame_key(3, 2, sha), d.path + "/known.png"}};
  EXPECT_EQ(keep_png(d.path + "/out.png", 3, 2, px, sha, &known), "");
  EXPECT_EQ(read_bytes(d.path + "/out.png"), "the reference's file");
  EXPECT_EQ(inode(d.path + "/out.png"), inode(d.path + "/known.png"));
}

TEST(KeepPng, TheSameBytesInAnotherShapeOrOtherPixelsAreEncoded) {
  Dir d;
  const std::vector<uint8_t> px = pixels(3, 2, 40);
  const std::string sha = sha256_hex(px);
  write(d.path + "/known.png", "the reference's file");
  const KnownPngs known = {{frame_key(3, 2, sha), d.path + "/known.png"}};
  // 2x3 has the bytes of 3x2 (one colour): a frame of another size, encoded as itself.
  ASSERT_EQ(keep_png(d.path + "/tall.png", 2, 3, px, sha, &known), "");
  const cv::Mat tall = compare::load_rgba8(d.path + "/tall.png");
  EXPECT_EQ(tall.cols, 2);
  EXPECT_EQ(tall.rows, 3);
  const std::vector<uint8_t> other = pixels(3, 2, 41);
  ASSERT_EQ(keep_png(d.path + "/other.png", 3, 2, other, sha256_hex(other), &known), "");
  EXPECT_EQ(compare::load_rgba8(d.path + "/other.png").at<cv::Vec4b>(0, 0)[0], 41);
}

TEST(KeepPng, AKnownPngThatIsGoneIsEncodedAfterAll) {
  Dir d;
  const std::vector<uint8_t> px = pixels(3, 2, 40);
  const std::string sha = sha256_hex(px);
  const KnownPngs known = {{frame_key(3, 2, sha), d.path + "/removed.png"}};
  ASSERT_EQ(keep_png(d.path + "/out.png", 3, 2, px, sha, &known), "");
  EXPECT_EQ(compare::load_rgba8(d.path + "/out.png").at<cv::Vec4b>(1, 2)[1], 40);
}

TEST(KeepPng, ALinkLeftAtThePathIsReplacedAndItsFileLeftAsItWas) {
  Dir d;
  write(d.path + "/cache.png", "a cached reference frame");
  fs::create_hard_link(d.path + "/cache.png", d.path + "/out.png");
  const std::vector<uint8_t> px = pixels(3, 2, 40);
  ASSERT_EQ(keep_png(d.path + "/out.png", 3, 2, px, sha256_hex(px), nullptr), "");
  EXPECT_EQ(read_bytes(d.path + "/cache.png"), "a cached reference frame");
  EXPECT_NE(inode(d.path + "/out.png"), inode(d.path + "/cache.png"));
  EXPECT_EQ(compare::load_rgba8(d.path + "/out.png").cols, 3);
}

}  // namespace
}  // namespace glgrade::run
