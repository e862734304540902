// The window: an OSMesa framebuffer standing in for the client area, and what the window shows.
//
// Single-buffered, the window shows what has been drawn so far (read back on demand).
// Double-buffered, it shows the last buffer passed to auxSwapBuffers: a program that never swaps
// shows the empty (black) window, as it would on Windows.
#include <GL/osmesa.h>

#include <cstring>

#include "rt_log.h"
#include "runtime.h"

namespace glgrade::rt {
namespace {

// Always RGBA: llvmpipe's OSMESA_RGB (3 bytes per pixel) writes scrambled pixels in Mesa 22.3,
// so a window without AUX_ALPHA still has 8 alpha bits (see docs/runtime.md, limitations).
struct Config {
  GLenum format = OSMESA_RGBA;
  int depth = 0, stencil = 0, accum = 0;
  bool operator==(const Config&) const = default;
};

OSMesaContext g_ctx = nullptr;
Config g_cfg;
std::vector<uint8_t> g_buffer;  // OSMesa's colour buffer, rows bottom-up
int g_w = 0, g_h = 0;
bool g_open = false;
DisplayMode g_mode;
int g_req_w = 300, g_req_h = 300;  // auxInitPosition's size (the Microsoft default is 300)
Image g_front;                     // double-buffered: what the last swap presented
Image g_visible;
long g_frames = 0;
double g_visible_since = 0;
bool g_flushed_in_display = false;

int bytes_per_pixel() {
  return g_cfg.format == OSMESA_RGBA ? 4 : 3;
}

bool make_current() {
  g_buffer.assign(static_cast<size_t>(g_w) * g_h * bytes_per_pixel(), 0);
  if (!OSMesaMakeCurrent(g_ctx, g_buffer.data(), GL_UNSIGNED_BYTE, g_w, g_h)) return false;
  // Without AUX_ALPHA the window has no alpha: GL then reads destination alpha as 1. Gallium's
  // OSMesa renders into its own buffer (copied into ours on flush), so the alpha is set to 1
  // by a clear; alpha writes then stay masked (keep_alpha_at_one).
  if (!g_mode.alpha()) {
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPopAttrib();
  }
  return true;
}

void create_context(const Config& cfg) {
  if (g_ctx && cfg == g_cfg) return;
  if (g_ctx) OSMesaDestroyContext(g_ctx);
  g_cfg = cfg;
  g_ctx = OSMesaCreateContextExt(cfg.format, cfg.depth, cfg.stencil, cfg.accum, nullptr);
  if (!g_ctx) {
    fault("grader", "OSMesaCreateContextExt failed");
    finish_run(70);
  }
}

// What the framebuffer holds now, as the window would show it (opaque, top-down).
void read_framebuffer(Image& out) {
  glFinish();
  out.width = g_w;
  out.height = g_h;
  out.rgba.resize(static_cast<size_t>(g_w) * g_h * 4);
  const int bpp = bytes_per_pixel();
  for (int y = 0; y < g_h; ++y) {
    const uint8_t* src = g_buffer.data() + static_cast<size_t>(g_h - 1 - y) * g_w * bpp;
    uint8_t* dst = out.rgba.data() + static_cast<size_t>(y) * g_w * 4;
    for (int x = 0; x < g_w; ++x, src += bpp, dst += 4) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
      dst[3] = 255;
    }
  }
}

void black(Image& img, int w, int h) {
  img.width = w;
  img.height = h;
  img.rgba.assign(static_cast<size_t>(w) * h * 4, 0);
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
}

void keep_alpha_at_one() {
  if (!g_open || g_mode.alpha()) return;
  GLboolean m[4];
  glGetBooleanv(GL_COLOR_WRITEMASK, m);
  if (m[3]) glColorMask(m[0], m[1], m[2], GL_FALSE);
}

}  // namespace

// A window without AUX_ALPHA keeps its alpha at 1 by masking alpha writes (keep_alpha_at_one).
// llvmpipe cannot clear under a partial mask: it draws a quad through a fragment shader that a
// run first compiles (a run's first clear 14 ms with a warm shader cache, 28 without, against
// 1.5 for a clear; each later one 0.3 against 0.1). With red, green and blue writable, a clear of
// all four channels to the clear colour with alpha 1 leaves the same pixels (llvmpipe rounds both
// alike: 4041 colours in and beyond 0..1 checked) and the alpha where it is kept. Any other mask,
// or a clear compiled into a display list (where the state set here would be recorded too), is
// GL's own.
void clear(GLbitfield mask) {
  if (!(mask & GL_COLOR_BUFFER_BIT) || !g_open || g_mode.alpha()) return glClear(mask);
  // Between glBegin and glEnd a query fails and leaves these as they are: GL's own clear then
  // records the error it would have.
  GLint list = 0;
  glGetIntegerv(GL_LIST_INDEX, &list);
  GLboolean m[4] = {GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE};
  glGetBooleanv(GL_COLOR_WRITEMASK, m);
  if (list != 0 || !m[0] || !m[1] || !m[2] || m[3]) return glClear(mask);
  GLfloat c[4] = {0, 0, 0, 0};
  glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(c[0], c[1], c[2], 1);
  glClear(mask);
  glClearColor(c[0], c[1], c[2], c[3]);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
}

nlohmann::json DisplayMode::to_json() const {
  return {{"raw", raw},           {"double", double_buffer()}, {"rgb", !index()},
          {"alpha", alpha()},     {"depth", depth_bits() > 0}, {"depth_bits", depth_bits()},
          {"stencil", stencil()}, {"accum", accum()}};
}

// Paying OSMesa/llvmpipe start-up (the screen, LLVM's initialisation, the first context) here,
// while the host is still compiling the student's code, takes it off a run's critical path.
// Drawing to warm shader variants was measured to gain nothing: the program's first frames
// took as long with as without.
void warm_up() {
  g_w = g_h = 300;
  create_context(Config{});
  make_current();
}

void set_mode(unsigned raw) {
  // Bits outside the known ones (a program passing GL_DOUBLE by mistake) are ignored.
  const unsigned known = AUX_INDEX | AUX_DOUBLE | AUX_INDIRECT | AUX_ACCUM | AUX_ALPHA |
                         AUX_DEPTH24 | AUX_STENCIL | AUX_AUX | AUX_DEPTH16 | AUX_FIXED_332_PAL;
  g_mode.raw = raw & known;
}
const DisplayMode& mode() {
  return g_mode;
}

void set_requested_geometry(int, int, int w, int h) {
  if (w > 0 && h > 0) {
    g_req_w = w;
    g_req_h = h;
  }
}

void open_window(const std::string& title) {
  if (g_open) return;
  const script::Script& s = current_script();
  g_w = s.window_width.value_or(std::min(g_req_w, 4096));
  g_h = s.window_height.value_or(std::min(g_req_h, 4096));
  if (g_mode.index())
    glgrade_rt_log("colour-index mode (AUX_INDEX) is rendered as RGB; glIndex has no effect");
  Config cfg;
  cfg.depth = g_mode.depth_bits();
  cfg.stencil = g_mode.stencil() ? 8 : 0;
  cfg.accum = g_mode.accum() ? 16 : 0;
  create_context(cfg);
  make_current();
  g_open = true;
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  keep_alpha_at_one();
  glClearColor(0, 0, 0, 0);
  clear(GL_COLOR_BUFFER_BIT);
  glLoadIdentity();
  black(g_front, g_w, g_h);
  send({{"type", "window"},
        {"title", title},
        {"width", g_w},
        {"height", g_h},
        {"display_mode", g_mode.to_json()}});
}

bool window_open() {
  return g_open;
}
int width() {
  return g_w;
}
int height() {
  return g_h;
}

void resize(int w, int h) {
  g_w = w;
  g_h = h;
  make_current();
  black(g_front, w, h);
}

void swap_buffers() {
  if (!g_open || !g_mode.double_buffer()) return;  // a no-op on a single-buffered window
  read_framebuffer(g_front);
  ++g_frames;
  g_visible_since = now_ms();
  on_frame_presented();
}

void on_flush(bool) {
  if (!g_open || g_mode.double_buffer()) return;
  ++g_frames;
  g_flushed_in_display = true;
  g_visible_since = now_ms();
  on_frame_presented();
}

void end_of_display() {
  if (g_open && !g_mode.double_buffer() && !g_flushed_in_display) {
    ++g_frames;
    g_visible_since = now_ms();
  }
  g_flushed_in_display = false;
}

const Image& visible() {
  if (!g_open) {
    black(g_visible, g_w ? g_w : g_req_w, g_h ? g_h : g_req_h);
    return g_visible;
  }
  if (g_mode.double_buffer()) return g_front;
  read_framebuffer(g_visible);
  return g_visible;
}

long frames_presented() {
  return g_frames;
}
double visible_since_ms() {
  return g_visible_since;
}

}  // namespace glgrade::rt

extern "C" void glgrade_rt_on_flush(int is_finish) {
  glgrade::rt::on_flush(is_finish != 0);
}
extern "C" void glgrade_rt_on_color_mask(void) {
  glgrade::rt::keep_alpha_at_one();
}
extern "C" void glgrade_rt_clear(unsigned mask) {
  glgrade::rt::clear(mask);
}
