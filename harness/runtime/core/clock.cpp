// One virtual clock for the whole run. It starts at 0 when the program starts and moves only
// when the program sleeps, reads a clock, or the script lets time pass; nothing really sleeps,
// so a display loop with Sleep(70) finishes at once and every frame keeps its virtual time.
//
// Each clock read costs kReadCostMs: a busy-wait on GetTickCount() or clock() still ends.
// The libc entry points are reached through `ld --wrap` (the student's link only, see
// harness/build), so Mesa and the runtime keep the real clocks.
#include <sys/time.h>
#include <time.h>

#include "runtime.h"

namespace glgrade::rt {
namespace {
double g_now_ms = 0;
constexpr double kReadCostMs = 0.1;

double read_clock() {
  advance_to(g_now_ms + kReadCostMs);
  return g_now_ms;
}
}  // namespace

double now_ms() {
  return g_now_ms;
}

void advance_to(double t) {
  if (!(t > g_now_ms)) return;
  take_due_captures(t);
  g_now_ms = t;
  // Inside the program's code (a callback, or main after the window opened) the script may
  // go on: captures and waits need no event loop.
  if (callback_depth() > 0 && window_open()) pump_in_callback();
}

}  // namespace glgrade::rt

using glgrade::rt::advance_to;
using glgrade::rt::now_ms;

extern "C" {

void Sleep(DWORD ms) {
  advance_to(now_ms() + ms);
}
DWORD GetTickCount(void) {
  return static_cast<DWORD>(glgrade::rt::read_clock());
}
ULONGLONG GetTickCount64(void) {
  return static_cast<ULONGLONG>(glgrade::rt::read_clock());
}
DWORD timeGetTime(void) {
  return static_cast<DWORD>(glgrade::rt::read_clock());
}

BOOL QueryPerformanceFrequency(LONGLONG* f) {
  if (f) *f = 1000000;
  return TRUE;
}
BOOL QueryPerformanceCounter(LONGLONG* c) {
  if (c) *c = static_cast<LONGLONG>(glgrade::rt::read_clock() * 1000.0);
  return TRUE;
}

clock_t __wrap_clock(void) {
  return static_cast<clock_t>(glgrade::rt::read_clock() * (CLOCKS_PER_SEC / 1000.0));
}

time_t __wrap_time(time_t* out) {
  time_t t = static_cast<time_t>(glgrade::rt::read_clock() / 1000.0);
  if (out) *out = t;
  return t;
}

int __wrap_gettimeofday(struct timeval* tv, void*) {
  double ms = glgrade::rt::read_clock();
  if (tv) {
    tv->tv_sec = static_cast<time_t>(ms / 1000);
    tv->tv_usec = static_cast<suseconds_t>((ms - tv->tv_sec * 1000.0) * 1000);
  }
  return 0;
}

int __wrap_clock_gettime(clockid_t, struct timespec* ts) {
  double ms = glgrade::rt::read_clock();
  if (ts) {
    ts->tv_sec = static_cast<time_t>(ms / 1000);
    ts->tv_nsec = static_cast<long>((ms - ts->tv_sec * 1000.0) * 1e6);
  }
  return 0;
}

int __wrap_usleep(useconds_t us) {
  advance_to(now_ms() + us / 1000.0);
  return 0;
}

unsigned __wrap_sleep(unsigned s) {
  advance_to(now_ms() + s * 1000.0);
  return 0;
}

int __wrap_nanosleep(const struct timespec* req, struct timespec* rem) {
  if (req) advance_to(now_ms() + req->tv_sec * 1000.0 + req->tv_nsec / 1e6);
  if (rem) *rem = {0, 0};
  return 0;
}

}  // extern "C"
