// Small image files written by the tests, and a fixture that runs each test in a fresh folder
// (the loaders resolve paths against the current directory, as in the runner).
#pragma once

#include <GL/glaux.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

struct Rgb {
  uint8_t r, g, b;
  bool operator==(const Rgb&) const = default;
};

// Texel (x, y) of a test image, y counting from the bottom row; all distinct.
Rgb TestTexel(int x, int y);

struct BmpSpec {
  int width = 4, height = 2;
  int bpp = 24;           // 8 (palettized), 24 or 32
  bool top_down = false;  // negative height, rows stored top row first
  int header_size = 40;   // 40, 108 or 124
};
// A BMP of TestTexel colours.
std::vector<uint8_t> MakeBmp(const BmpSpec& spec);

void WriteFile(const std::string& path, const std::vector<uint8_t>& bytes);

// The texel of a loaded record, rows bottom-up.
Rgb TexelOf(const AUX_RGBImageRec* rec, int x, int y);
void FreeRecord(AUX_RGBImageRec* rec);

class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  std::string dir_;

 private:
  std::string old_cwd_;
};
