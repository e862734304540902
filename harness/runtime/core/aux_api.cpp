// The GLAUX window and event-loop entry points (GLAUX-API.md, "What the runtime does").
#include <cwchar>
#include <string>

#include "rt_log.h"
#include "runtime.h"

using namespace glgrade;

namespace {
GLenum g_policy = AUX_MINIMUM_CRITERIA;
GLint g_mode_id = 0;

// Opaque handles the program only passes around; never dereferenced.
template <typename H>
H handle() {
  return reinterpret_cast<H>(static_cast<uintptr_t>(0x1000));
}
}  // namespace

extern "C" {

void APIENTRY auxInitDisplayMode(GLenum mode) {
  rt::set_mode(mode);
}

void APIENTRY auxInitPosition(int x, int y, int w, int h) {
  rt::set_requested_geometry(x, y, w, h);
}

GLenum APIENTRY auxInitWindowA(LPCSTR title) {
  rt::open_window(title ? title : "");
  return GL_TRUE;
}

GLenum APIENTRY auxInitWindowW(LPCWSTR title) {
  return auxInitWindowA(rt::narrow(title).c_str());
}

void APIENTRY auxCloseWindow(void) {}

void APIENTRY auxQuit(void) {
  rt::mark_done_on_quit();
  rt::finish_run(0);
}

void APIENTRY auxSwapBuffers(void) {
  rt::swap_buffers();
}

void APIENTRY auxMainLoop(AUXMAINPROC display) {
  rt::callbacks().display = display;
  int depth = rt::enter_event_loop();
  rt::run_main_loop();
  rt::leave_event_loop(depth);
}

void APIENTRY auxExposeFunc(AUXEXPOSEPROC f) {
  rt::callbacks().expose = f;
}

void APIENTRY auxReshapeFunc(AUXRESHAPEPROC f) {
  // As the original: the reshape function serves for both reshape and expose.
  rt::callbacks().reshape = f;
  rt::callbacks().expose = reinterpret_cast<AUXEXPOSEPROC>(f);
}

void APIENTRY auxIdleFunc(AUXIDLEPROC f) {
  rt::callbacks().idle = f;
}

void APIENTRY auxKeyFunc(int key, AUXKEYPROC f) {
  rt::add_key(key, f);
}

void APIENTRY auxMouseFunc(int button, int mode, AUXMOUSEPROC f) {
  rt::add_mouse(button, mode, f);
}

void APIENTRY auxGetMouseLoc(int* x, int* y) {
  rt::mouse_location(x, y);
}

HWND APIENTRY auxGetHWND(void) {
  return handle<HWND>();
}
HDC APIENTRY auxGetHDC(void) {
  return handle<HDC>();
}
HGLRC APIENTRY auxGetHGLRC(void) {
  return handle<HGLRC>();
}

GLenum APIENTRY auxInitDisplayModePolicy(GLenum policy) {
  g_policy = policy;
  return GL_TRUE;
}
GLenum APIENTRY auxInitDisplayModeID(GLint id) {
  g_mode_id = id;
  return GL_TRUE;
}
GLenum APIENTRY auxGetDisplayModePolicy(void) {
  return g_policy;
}
GLint APIENTRY auxGetDisplayModeID(void) {
  return g_mode_id;
}
GLenum APIENTRY auxGetDisplayMode(void) {
  return rt::mode().raw;
}

}  // extern "C"
