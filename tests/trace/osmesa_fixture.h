// A current OSMesa context on a malloc'ed buffer, fresh for each test, so GL state set by one
// test cannot leak into another.
#pragma once

#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <vector>

#include "trace.h"

namespace glgrade::trace::testing {

class OSMesaTest : public ::testing::Test {
 protected:
  static constexpr int kWidth = 64;
  static constexpr int kHeight = 48;

  void SetUp() override {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx_, nullptr);
    pixels_.assign(kWidth * kHeight * 4, 0);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight));
    reset();
  }
  void TearDown() override {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    if (ctx_) OSMesaDestroyContext(ctx_);
  }

  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> pixels_;
};

}  // namespace glgrade::trace::testing
