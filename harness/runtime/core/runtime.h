// The runtime's state inside the runner process: one window, one script, one virtual clock.
// Everything here runs on the student's thread; the student's code calls in through the aux,
// Windows and libc entry points (aux_api.cpp, winapi.cpp, clock.cpp).
#pragma once

#include <GL/glaux.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "script/script.h"

namespace glgrade::rt {

// The display mode bits GLAUX-API.md lists; anything else a program passes is ignored.
struct DisplayMode {
  unsigned raw = 0;
  bool double_buffer() const { return raw & AUX_DOUBLE; }
  bool alpha() const { return raw & AUX_ALPHA; }
  int depth_bits() const { return (raw & AUX_DEPTH24) ? 24 : (raw & AUX_DEPTH16) ? 16 : 0; }
  bool stencil() const { return raw & AUX_STENCIL; }
  bool accum() const { return raw & AUX_ACCUM; }
  bool index() const { return raw & AUX_INDEX; }
  nlohmann::json to_json() const;
};

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // top-down rows, alpha 255: what the window shows
};

// A wide string from a W entry point, for logs and titles (non-ASCII shows as '?').
inline std::string narrow(const wchar_t* w) {
  std::string s;
  for (; w && *w; ++w) s += (*w < 0x80) ? static_cast<char>(*w) : '?';
  return s;
}

// --- results channel (channel.cpp) ---
void send(const nlohmann::json& header, const void* payload = nullptr, size_t bytes = 0);
void fault(const char* who, const std::string& message);  // sends "fault"; does not exit

// --- virtual clock (clock.cpp) ---
double now_ms();
// Moves the clock forward to t (no-op if t <= now). Captures armed for times the clock leaves
// are taken first; inside a callback the script is pumped, which may end the run.
void advance_to(double t);

// --- window (window.cpp) ---
void warm_up();                              // before the student's code is loaded
void open_window(const std::string& title);  // at auxInitWindow
bool window_open();
int width();
int height();
const DisplayMode& mode();
void set_mode(unsigned raw);
void set_requested_geometry(int x, int y, int w, int h);
void resize(int w, int h);   // reallocates the framebuffer
void clear(GLbitfield mask);  // a program's glClear (keeps alpha at 1 without AUX_ALPHA)
void swap_buffers();         // double-buffered present
void on_flush(bool finish);  // single-buffered present hint
void end_of_display();       // after each display callback
const Image& visible();      // what the window shows now
long frames_presented();
double visible_since_ms();

// --- callbacks and events (events.cpp) ---
struct Callbacks {
  AUXMAINPROC display = nullptr;
  AUXRESHAPEPROC reshape = nullptr;
  AUXEXPOSEPROC expose = nullptr;
  AUXIDLEPROC idle = nullptr;
};
Callbacks& callbacks();
int callback_depth();    // > 0 while the student's code runs outside the event loop
int enter_event_loop();  // auxMainLoop: the loop itself is not the program's code
void leave_event_loop(int depth);
void enter_program();  // the runner, around the program's main
void call_display();
void call_reshape();
void call_idle();
void add_key(int key, AUXKEYPROC f);
void add_mouse(int button, int mode, AUXMOUSEPROC f);
bool dispatch_key(int code);  // true if any handler ran
bool dispatch_mouse(int button, int mode, int x, int y);
void mouse_location(int* x, int* y);

// --- the script (player.cpp) ---
void load_script(const script::Script& s);
const script::Script& current_script();
void run_main_loop();     // from auxMainLoop: start-up, then the steps; returns when done
void pump_in_callback();  // from the clock, while a callback runs (once the window shows a frame)
void pump_waiting_for_input();  // the program waits for a key (_getch): the script plays now
void mark_done_on_quit();       // auxQuit on the script's last step ends the script
void take_capture(const std::string& name, double at_ms);
// Takes the armed at_ms captures the clock leaves behind as it moves to `to`.
void take_due_captures(double to);
// The program presented a frame (glFlush/glFinish single-buffered, auxSwapBuffers).
void on_frame_presented();

// --- ending the run (runner) ---
[[noreturn]] void finish_run(int exit_code);  // sends "end", exits the process
void send_end();

}  // namespace glgrade::rt
