#include "harness/compare/colour.h"

#include <gtest/gtest.h>

namespace glgrade::compare {
namespace {

// Pairs from Sharma, Wu, Dalal (2005), "The CIEDE2000 color-difference formula: implementation
// notes, supplementary test data, and mathematical observations", Table 1.
TEST(Ciede2000, MatchesSharmaTestData) {
  EXPECT_NEAR(ciede2000({50, 2.6772, -79.7751}, {50, 0, -82.7485}), 2.0425, 1e-4);
  EXPECT_NEAR(ciede2000({50, 0, 0}, {50, -1, 2}), 2.3669, 1e-4);
  EXPECT_NEAR(ciede2000({50, 2.5, 0}, {73, 25, -18}), 27.1492, 1e-4);
  EXPECT_NEAR(ciede2000({50, 2.5, 0}, {61, -5, 29}), 22.8977, 1e-4);
  EXPECT_NEAR(ciede2000({2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}), 0.9082, 1e-4);
}

TEST(Ciede2000, IsZeroForEqualColoursAndSymmetric) {
  const Lab a = srgb8_to_lab(200, 30, 90), b = srgb8_to_lab(20, 130, 190);
  EXPECT_EQ(ciede2000(a, a), 0.0);
  EXPECT_NEAR(ciede2000(a, b), ciede2000(b, a), 1e-9);
}

TEST(SrgbToLab, WhiteAndBlackAreTheLightnessExtremes) {
  const Lab w = srgb8_to_lab(255, 255, 255), k = srgb8_to_lab(0, 0, 0);
  EXPECT_NEAR(w.L, 100, 1e-3);
  EXPECT_NEAR(w.a, 0, 1e-2);
  EXPECT_NEAR(w.b, 0, 1e-2);
  EXPECT_NEAR(k.L, 0, 1e-9);
  const Lab red = srgb8_to_lab(255, 0, 0);  // textbook value L 53.24, a 80.09, b 67.20
  EXPECT_NEAR(red.L, 53.24, 0.02);
  EXPECT_NEAR(red.a, 80.09, 0.05);
  EXPECT_NEAR(red.b, 67.20, 0.05);
}

}  // namespace
}  // namespace glgrade::compare
