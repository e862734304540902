// Callback tables and event dispatch, as the Microsoft aux sample does it: a key table of 200
// (every handler registered for a key runs), three mouse tables of 20 (down, up, move), and a
// redraw after every handled event.
#include <vector>

#include "rt_log.h"
#include "runtime.h"

namespace glgrade::rt {
namespace {

struct KeyEntry {
  int key;
  AUXKEYPROC f;
};
struct MouseEntry {
  int button;
  AUXMOUSEPROC f;
};

constexpr size_t kKeyTable = 200;
constexpr size_t kMouseTable = 20;

Callbacks g_cb;
std::vector<KeyEntry> g_keys;
std::vector<MouseEntry> g_mouse[3];  // AUX_MOUSEDOWN, AUX_MOUSEUP, AUX_MOUSELOC
int g_depth = 0;
int g_mouse_x = 0, g_mouse_y = 0;

int table_of(int mode) {
  switch (mode) {
    case AUX_MOUSEDOWN:
      return 0;
    case AUX_MOUSEUP:
      return 1;
    case AUX_MOUSELOC:
      return 2;
  }
  return -1;
}

struct InCallback {
  InCallback() { ++g_depth; }
  ~InCallback() { --g_depth; }
};

// The default reshape auxInitWindow installs: pixels, origin at the lower left.
void default_reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

}  // namespace

Callbacks& callbacks() {
  return g_cb;
}
int callback_depth() {
  return g_depth;
}
int enter_event_loop() {
  int d = g_depth;
  g_depth = 0;
  return d;
}
void leave_event_loop(int depth) {
  g_depth = depth;
}
void enter_program() {
  ++g_depth;
}

void call_display() {
  if (g_cb.display) {
    InCallback in;
    g_cb.display();
  }
  end_of_display();
}

void call_reshape() {
  InCallback in;
  if (g_cb.reshape)
    g_cb.reshape(width(), height());
  else
    default_reshape(width(), height());
  if (g_cb.expose) g_cb.expose(width(), height());
}

void call_idle() {
  if (!g_cb.idle) return;
  InCallback in;
  g_cb.idle();
}

void add_key(int key, AUXKEYPROC f) {
  if (!f) return;
  if (g_keys.size() >= kKeyTable) {
    glgrade_rt_log("auxKeyFunc: the key table holds %zu handlers; this one is ignored", kKeyTable);
    return;
  }
  g_keys.push_back({key, f});
}

void add_mouse(int button, int mode, AUXMOUSEPROC f) {
  int t = table_of(mode);
  if (t < 0 || !f) {
    glgrade_rt_log("auxMouseFunc: mode %d is not AUX_MOUSEDOWN, AUX_MOUSEUP or AUX_MOUSELOC", mode);
    return;
  }
  if (g_mouse[t].size() >= kMouseTable) {
    glgrade_rt_log("auxMouseFunc: the mouse table holds %zu handlers; this one is ignored",
                   kMouseTable);
    return;
  }
  g_mouse[t].push_back({button, f});
}

bool dispatch_key(int code) {
  bool handled = false;
  // Copy: a handler may register more handlers while we iterate.
  std::vector<KeyEntry> keys = g_keys;
  for (const KeyEntry& k : keys) {
    if (k.key != code) continue;
    InCallback in;
    k.f();
    handled = true;
  }
  return handled;
}

bool dispatch_mouse(int button, int mode, int x, int y) {
  g_mouse_x = x;
  g_mouse_y = y;
  int t = table_of(mode);
  if (t < 0) return false;
  bool handled = false;
  std::vector<MouseEntry> entries = g_mouse[t];
  for (const MouseEntry& m : entries) {
    if (!(m.button & button)) continue;
    AUX_EVENTREC ev{};
    ev.event = mode;
    ev.data[AUX_MOUSEX] = x;
    ev.data[AUX_MOUSEY] = y;
    ev.data[AUX_MOUSESTATUS] = button;
    InCallback in;
    m.f(&ev);
    handled = true;
  }
  return handled;
}

void mouse_location(int* x, int* y) {
  if (x) *x = g_mouse_x;
  if (y) *y = g_mouse_y;
}

}  // namespace glgrade::rt
