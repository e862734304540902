#include "gl_fixture.h"

#include <GL/gl.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "font/rt_font.h"
#include "shapes/rt_shapes.h"
#include "test_log.h"

void GlTest::SetUp() {
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  ASSERT_NE(ctx_, nullptr);
  buffer_.assign(kSize * kSize * 4, 0);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize));
  // A new context: the lists the runtime remembers belong to the last one.
  glgrade_rt_shapes_reset();
  glgrade_rt_font_reset();
  CapturedLog().clear();
  glViewport(0, 0, kSize, kSize);
  Clear();
}

void GlTest::TearDown() {
  // GLGRADE_TEST_DUMP=dir keeps the last frame of each test as a PPM, to look at failures.
  if (const char* dir = std::getenv("GLGRADE_TEST_DUMP")) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string path =
        std::string(dir) + "/" + info->test_suite_name() + "." + info->name() + ".ppm";
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
      std::fprintf(f, "P6 %d %d 255\n", kSize, kSize);
      for (int y = kSize - 1; y >= 0; y--)
        for (int x = 0; x < kSize; x++) std::fwrite(Pixel(x, y), 1, 3, f);
      std::fclose(f);
    }
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx_);
}

void GlTest::Clear() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2, 2, -2, 2, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor3f(1, 1, 1);
}

const uint8_t* GlTest::Pixel(int x, int y) {
  glFinish();
  // OSMesa's buffer has row 0 at the bottom, like GL window coordinates.
  return &buffer_[(static_cast<size_t>(y) * kSize + x) * 4];
}

bool GlTest::Lit(int x, int y) {
  if (x < 0 || y < 0 || x >= kSize || y >= kSize) return false;
  const uint8_t* p = Pixel(x, y);
  return p[0] > 16 || p[1] > 16 || p[2] > 16;
}

bool GlTest::LitAt(double wx, double wy) {
  return Lit(static_cast<int>(std::floor((wx + 2) * kPixelsPerUnit)),
             static_cast<int>(std::floor((wy + 2) * kPixelsPerUnit)));
}

int GlTest::LitCount() {
  int n = 0;
  for (int y = 0; y < kSize; y++)
    for (int x = 0; x < kSize; x++) n += Lit(x, y);
  return n;
}

PixelBox GlTest::LitBounds() {
  PixelBox b{kSize, kSize, -1, -1};
  for (int y = 0; y < kSize; y++)
    for (int x = 0; x < kSize; x++)
      if (Lit(x, y)) {
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
      }
  if (b.x1 < 0) b = PixelBox{};
  return b;
}

double GlTest::MaxLitRadius() {
  double best = 0;
  const double c = kSize / 2.0;
  for (int y = 0; y < kSize; y++)
    for (int x = 0; x < kSize; x++)
      if (Lit(x, y)) best = std::max(best, std::hypot(x + 0.5 - c, y + 0.5 - c));
  return best;
}

std::vector<uint8_t> GlTest::Snapshot() {
  glFinish();
  return buffer_;
}
