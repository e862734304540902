#include "image_files.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "test_log.h"

Rgb TestTexel(int x, int y) {
  return Rgb{static_cast<uint8_t>(20 + 60 * x), static_cast<uint8_t>(30 + 150 * y),
             static_cast<uint8_t>(250 - 50 * x - 20 * y)};
}

namespace {
void Put16(std::vector<uint8_t>* v, uint32_t x) {
  v->push_back(x & 0xFF);
  v->push_back((x >> 8) & 0xFF);
}
void Put32(std::vector<uint8_t>* v, uint32_t x) {
  Put16(v, x & 0xFFFF);
  Put16(v, x >> 16);
}
}  // namespace

std::vector<uint8_t> MakeBmp(const BmpSpec& s) {
  const bool pal = s.bpp == 8;
  // The palette holds the texels in row-major bottom-up order, reversed so that index order
  // and texel order differ.
  const int ncolours = pal ? s.width * s.height : 0;
  auto index_of = [&](int x, int y) { return ncolours - 1 - (y * s.width + x); };
  const size_t stride = ((s.width * s.bpp + 31) / 32) * 4;
  const size_t off = 14 + s.header_size + 4 * ncolours;
  std::vector<uint8_t> f;
  f.push_back('B');
  f.push_back('M');
  Put32(&f, static_cast<uint32_t>(off + stride * s.height));
  Put32(&f, 0);
  Put32(&f, static_cast<uint32_t>(off));
  Put32(&f, s.header_size);
  Put32(&f, s.width);
  Put32(&f, static_cast<uint32_t>(s.top_down ? -s.height : s.height));
  Put16(&f, 1);
  Put16(&f, s.bpp);
  Put32(&f, 0);  // BI_RGB
  Put32(&f, static_cast<uint32_t>(stride * s.height));
  Put32(&f, 2835);
  Put32(&f, 2835);
  Put32(&f, ncolours);
  Put32(&f, 0);
  while (f.size() < 14 + static_cast<size_t>(s.header_size)) f.push_back(0);
  for (int i = 0; i < ncolours; i++) {
    const int t = ncolours - 1 - i;
    const Rgb c = TestTexel(t % s.width, t / s.width);
    f.insert(f.end(), {c.b, c.g, c.r, 0});
  }
  for (int row = 0; row < s.height; row++) {
    const int y = s.top_down ? s.height - 1 - row : row;
    std::vector<uint8_t> line;
    for (int x = 0; x < s.width; x++) {
      const Rgb c = TestTexel(x, y);
      if (pal) line.push_back(static_cast<uint8_t>(index_of(x, y)));
      if (s.bpp >= 24) line.insert(line.end(), {c.b, c.g, c.r});
      if (s.bpp == 32) line.push_back(0x7F);
    }
    line.resize(stride, 0);
    f.insert(f.end(), line.begin(), line.end());
  }
  return f;
}

void WriteFile(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path().empty()
                                          ? std::filesystem::path(".")
                                          : std::filesystem::path(path).parent_path());
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr) << path;
  ASSERT_EQ(std::fwrite(bytes.data(), 1, bytes.size(), f), bytes.size());
  std::fclose(f);
}

Rgb TexelOf(const AUX_RGBImageRec* rec, int x, int y) {
  const unsigned char* p = rec->data + (static_cast<size_t>(y) * rec->sizeX + x) * 3;
  return Rgb{p[0], p[1], p[2]};
}

void FreeRecord(AUX_RGBImageRec* rec) {
  if (rec) std::free(rec->data);
  std::free(rec);
}

void TempDirTest::SetUp() {
  char tmpl[] = "/tmp/glgrade-image-XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  dir_ = tmpl;
  old_cwd_ = std::filesystem::current_path();
  std::filesystem::current_path(dir_);
  CapturedLog().clear();
}

void TempDirTest::TearDown() {
  std::filesystem::current_path(old_cwd_);
  std::filesystem::remove_all(dir_);
}
