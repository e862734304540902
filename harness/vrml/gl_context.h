// The VRML renderer's window: an OSMesa (llvmpipe) context drawing into memory, no display.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glgrade::vrml {

class OffscreenGL {
 public:
  OffscreenGL() = default;
  OffscreenGL(const OffscreenGL&) = delete;
  OffscreenGL& operator=(const OffscreenGL&) = delete;
  ~OffscreenGL();

  // Creates the context (RGBA, 24-bit depth) and makes it current at w x h. On failure returns
  // false with a message: that is the grader's fault (Mesa missing), never the student's.
  bool open(int w, int h, std::string* error);
  // Reallocates the colour buffer; the context (and Coin's caches bound to it) survive.
  bool resize(int w, int h);
  int width() const { return width_; }
  int height() const { return height_; }

  // What the window shows after glFinish: RGBA8, rows top-down, alpha forced to 255 because a
  // window has no transparency (the GLAUX runner reports frames the same way).
  std::vector<uint8_t> read_top_down() const;

 private:
  void* ctx_ = nullptr;  // OSMesaContext, kept opaque so GL/osmesa.h stays out of this header
  std::vector<uint8_t> buffer_;
  int width_ = 0, height_ = 0;
};

}  // namespace glgrade::vrml
