// Plays the event script against the program, on the virtual clock.
//
// Time-only steps (capture, wait_ms, capture with at_ms) can also be played while the program
// is stuck inside one of its callbacks (a display() that loops with Sleep, lab 7 variant 2):
// the clock pumps the script whenever it moves. Event steps (keys, mouse, idle, resize) need the
// program back in the event loop; a program that keeps them waiting for kStuckMs of virtual time
// is reported as stuck; `settle` waits for that return on purpose, within its own bound. The
// current step stays current until it has fully run, so a capture is never taken before the idle
// calls or events that precede it.
//
// Nothing is played before the window shows the program's first frame: a clock read in main
// (start = GetTickCount() before auxMainLoop) or at the top of the first display moves the
// clock, but the first capture is still of what that display drew.
#include <algorithm>

#include "runtime.h"
#include "trace/trace.h"

namespace glgrade::rt {
namespace {

using namespace script;

constexpr double kStuckMs = 60000;

struct Armed {
  size_t step;
  double at_ms;
  bool taken = false;
};

Script g_script = default_script();
size_t g_idx = 0;
std::optional<double> g_wait_target;
std::vector<Armed> g_armed;
bool g_done = false;
bool g_pumping = false;
bool g_started =
    false;  // the event loop's start-up display is done, or the program waits for a key
double g_blocked_since = -1;
std::optional<double> g_settle_since;
int g_held_buttons = 0;

Armed* armed_for(size_t step) {
  for (Armed& a : g_armed)
    if (a.step == step) return &a;
  return nullptr;
}

void mark_script_done() {
  g_done = true;
  send({{"type", "script_done"},
        {"virtual_ms", now_ms()},
        {"frames_presented", frames_presented()}});
}

void note_returned_to_loop() {
  g_blocked_since = -1;
}

// The window shows something of the program's: the start-up display, or a frame it presented
// itself (a program that draws from main, or a display() that never returns).
bool started() {
  return g_started || frames_presented() > 0;
}

[[noreturn]] void end_stuck(const std::string& message) {
  send({{"type", "stuck"}, {"virtual_ms", now_ms()}, {"step", g_idx + 1}, {"message", message}});
  finish_run(0);
}

void redraw_if(bool handled) {
  if (handled) call_display();
  note_returned_to_loop();
}

void idle_once() {
  double t0 = now_ms();
  call_idle();
  note_returned_to_loop();
  advance_to(std::max(now_ms(), t0 + g_script.idle_tick_ms));
}

// Loop context: lets virtual time pass until `target`, calling the idle function as the event
// loop would, unless the step gets completed from inside a callback meanwhile.
void run_time_until(double target) {
  const size_t step = g_idx;
  while (now_ms() < target && g_idx == step && !g_done) {
    if (callbacks().idle)
      idle_once();
    else
      advance_to(target);
  }
}

void run_event_step(const Step& st) {
  if (const auto* k = std::get_if<Key>(&st)) {
    for (int i = 0; i < k->repeat; ++i) {
      bool handled = dispatch_key(k->code);
      if (k->code == AUX_ESCAPE) auxQuit();  // registered by auxInitWindow, runs after the rest
      redraw_if(handled);
    }
  } else if (const auto* m = std::get_if<Mouse>(&st)) {
    int b = button_mask(m->button);
    if (m->down)
      g_held_buttons |= b;
    else
      g_held_buttons &= ~b;
    redraw_if(dispatch_mouse(b, m->down ? AUX_MOUSEDOWN : AUX_MOUSEUP, m->x, m->y));
  } else if (const auto* d = std::get_if<Drag>(&st)) {
    int b = button_mask(d->button);
    g_held_buttons |= b;
    redraw_if(dispatch_mouse(b, AUX_MOUSEDOWN, d->from_x, d->from_y));
    for (int i = 1; i <= d->steps; ++i) {
      int x = d->from_x + (d->to_x - d->from_x) * i / d->steps;
      int y = d->from_y + (d->to_y - d->from_y) * i / d->steps;
      redraw_if(dispatch_mouse(g_held_buttons, AUX_MOUSELOC, x, y));
    }
    g_held_buttons &= ~b;
    redraw_if(dispatch_mouse(b, AUX_MOUSEUP, d->to_x, d->to_y));
  } else if (const auto* idle = std::get_if<Idle>(&st)) {
    for (int i = 0; i < idle->calls; ++i) idle_once();
  } else if (const auto* r = std::get_if<Resize>(&st)) {
    resize(r->width, r->height);
    call_reshape();
    call_display();
    note_returned_to_loop();
  }
}

void pump(bool in_callback) {
  if (g_pumping) return;
  g_pumping = true;
  while (g_idx < g_script.steps.size() && !g_done) {
    const Step& st = g_script.steps[g_idx];
    if (const auto* c = std::get_if<Capture>(&st)) {
      if (!c->at_ms) {
        take_capture(c->name, now_ms());
        ++g_idx;
        continue;
      }
      Armed* a = armed_for(g_idx);
      if (!a->taken && now_ms() >= *c->at_ms) {
        take_capture(c->name, *c->at_ms);
        a->taken = true;
      }
      if (a->taken) {
        ++g_idx;
        continue;
      }
      if (in_callback) break;
      g_pumping = false;  // idle calls may pump from inside their callbacks
      run_time_until(*c->at_ms);
      g_pumping = true;
      continue;
    }
    if (const auto* w = std::get_if<Wait>(&st)) {
      if (!g_wait_target) g_wait_target = now_ms() + w->ms;
      if (now_ms() >= *g_wait_target) {
        g_wait_target.reset();
        ++g_idx;
        continue;
      }
      if (in_callback) break;
      g_pumping = false;
      run_time_until(*g_wait_target);
      g_pumping = true;
      continue;
    }
    if (const auto* w = std::get_if<Settle>(&st)) {
      if (!in_callback) {  // back in the event loop: settled
        g_settle_since.reset();
        ++g_idx;
        continue;
      }
      if (!g_settle_since) g_settle_since = now_ms();
      if (now_ms() - *g_settle_since > w->max_ms)
        end_stuck("the program stayed inside one of its callbacks for more than " +
                  std::to_string(static_cast<long>(w->max_ms)) +
                  " ms of virtual time: script step " + std::to_string(g_idx + 1) +
                  " (settle) waited for it to return to the event loop");
      break;
    }
    // An event step: only the event loop can deliver it.
    if (in_callback) {
      if (g_blocked_since < 0) g_blocked_since = now_ms();
      if (now_ms() - g_blocked_since > kStuckMs)
        end_stuck(
            "the program stayed inside one of its callbacks for 60 s of virtual time without "
            "returning to the event loop, so script step " +
            std::to_string(g_idx + 1) + " could not be delivered");
      break;
    }
    g_pumping = false;
    run_event_step(st);
    g_pumping = true;
    ++g_idx;
  }
  g_pumping = false;
  if (g_idx >= g_script.steps.size() && !g_done) mark_script_done();
  // Still inside the program's callback with nothing left to do: the run is complete.
  if (g_done && in_callback) finish_run(0);
}

}  // namespace

void load_script(const Script& s) {
  g_script = s;
  g_armed.clear();
  for (size_t i = 0; i < s.steps.size(); ++i)
    if (const auto* c = std::get_if<Capture>(&s.steps[i]); c && c->at_ms)
      g_armed.push_back({i, *c->at_ms});
}

const Script& current_script() {
  return g_script;
}

// True when the step being played is the last one: an ESC there ends the script, not the run
// before its end.
static bool on_last_step() {
  return g_idx + 1 >= g_script.steps.size();
}

void mark_done_on_quit() {
  if (!g_done && on_last_step() && !g_script.steps.empty() &&
      !std::holds_alternative<Capture>(g_script.steps[g_idx]))
    mark_script_done();
}

void take_due_captures(double to) {
  if (!started()) return;  // what the window shows then is taken once it shows something
  for (Armed& a : g_armed) {
    if (a.taken || !(a.at_ms < to)) continue;
    a.taken = true;
    take_capture(std::get<Capture>(g_script.steps[a.step]).name, a.at_ms);
  }
}

void take_capture(const std::string& name, double at_ms) {
  const Image& img = visible();
  nlohmann::json state = window_open() ? trace::state_snapshot() : nlohmann::json::object();
  send({{"type", "frame"},
        {"name", name},
        {"width", img.width},
        {"height", img.height},
        {"virtual_ms", at_ms},
        {"frame", frames_presented()},
        {"presented_ms", visible_since_ms()},
        {"state", std::move(state)},
        {"trace", trace::summary_json()}},
       img.rgba.data(), img.rgba.size());
}

void run_main_loop() {
  if (!window_open()) open_window("");
  call_reshape();
  call_display();
  note_returned_to_loop();
  g_started = true;
  pump(false);
}

void pump_in_callback() {
  if (started()) pump(true);
}

void pump_waiting_for_input() {
  g_started = true;
  pump(true);
}

}  // namespace glgrade::rt
