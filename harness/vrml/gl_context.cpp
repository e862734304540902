#include "gl_context.h"

#include <GL/osmesa.h>
// osmesa.h pulls in GL/gl.h.

#include <cstring>

// Coin resolves every GL entry point beyond 1.1 through glXGetProcAddress[ARB], which it looks up
// with dlsym in the process. Debian's libGLX would hand out GLVND dispatch stubs that go nowhere
// without a GLX context; these definitions (exported from the executable, see CMakeLists.txt)
// win the lookup and give Coin OSMesa's real functions instead.
extern "C" __attribute__((visibility("default"))) void* glXGetProcAddressARB(
    const unsigned char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
}
extern "C" __attribute__((visibility("default"))) void* glXGetProcAddress(
    const unsigned char* name) {
  return glXGetProcAddressARB(name);
}

namespace glgrade::vrml {

OffscreenGL::~OffscreenGL() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

bool OffscreenGL::open(int w, int h, std::string* error) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) {
    *error = "OSMesaCreateContextExt failed (is Mesa's libOSMesa installed?)";
    return false;
  }
  ctx_ = ctx;
  if (!resize(w, h)) {
    *error =
        "OSMesaMakeCurrent failed for a " + std::to_string(w) + "x" + std::to_string(h) + " buffer";
    return false;
  }
  return true;
}

bool OffscreenGL::resize(int w, int h) {
  // OSMesa keeps a pointer to the buffer: allocate the new one before rebinding, drop the old one
  // after, so the context never points at freed memory.
  std::vector<uint8_t> fresh(static_cast<size_t>(w) * h * 4, 0);
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), fresh.data(), GL_UNSIGNED_BYTE, w, h))
    return false;
  buffer_.swap(fresh);
  width_ = w;
  height_ = h;
  glViewport(0, 0, w, h);
  return true;
}

std::vector<uint8_t> OffscreenGL::read_top_down() const {
  glFinish();
  const size_t row = static_cast<size_t>(width_) * 4;
  std::vector<uint8_t> out(row * height_);
  // OSMesa's buffer is bottom-up (OSMESA_Y_UP defaults to 1).
  for (int y = 0; y < height_; ++y)
    std::memcpy(out.data() + row * y, buffer_.data() + row * (height_ - 1 - y), row);
  for (size_t i = 3; i < out.size(); i += 4) out[i] = 255;
  return out;
}

}  // namespace glgrade::vrml
