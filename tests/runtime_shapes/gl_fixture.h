// A 128x128 OSMesa context with an orthographic view of [-2, 2]^2 (32 pixels per unit), and
// pixel probes over what was drawn.
#pragma once

#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

struct PixelBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive; empty when x1 < x0
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

class GlTest : public ::testing::Test {
 public:
  static constexpr int kSize = 128;
  static constexpr double kPixelsPerUnit = kSize / 4.0;

  void SetUp() override;
  void TearDown() override;

  // Probes are public so helpers outside the fixture can use them.
  // Clears to black and restores the default view and a white drawing colour.
  void Clear();
  // Pixel (x, y), y counting from the bottom row, has some colour.
  bool Lit(int x, int y);
  // The pixel that contains world point (wx, wy) of the default view.
  bool LitAt(double wx, double wy);
  int LitCount();
  PixelBox LitBounds();
  // The farthest lit pixel centre from the image centre, in pixels.
  double MaxLitRadius();
  std::vector<uint8_t> Snapshot();
  const uint8_t* Pixel(int x, int y);

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<uint8_t> buffer_;
};
