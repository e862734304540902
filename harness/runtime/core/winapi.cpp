// The Windows calls lab programs make, answered as a headless run can: message boxes are logged
// and answered with their default button, console reads return ESC at once.
#include <conio.h>

#include <cstdio>
#include <string>

#include "rt_log.h"
#include "runtime.h"

using namespace glgrade;

namespace {

int default_button(UINT type) {
  switch (type & 0xF) {
    case MB_YESNO:
      return IDYES;
    default:
      return IDOK;
  }
}
}  // namespace

extern "C" {

int MessageBoxA(HWND, LPCSTR text, LPCSTR caption, UINT type) {
  glgrade_rt_log("MessageBox \"%s\": %s", caption ? caption : "", text ? text : "");
  return default_button(type);
}

int MessageBoxW(HWND h, LPCWSTR text, LPCWSTR caption, UINT type) {
  return MessageBoxA(h, rt::narrow(text).c_str(), rt::narrow(caption).c_str(), type);
}

void PostQuitMessage(int code) {
  rt::mark_done_on_quit();
  rt::finish_run(code);
}

void ExitProcess(UINT code) {
  rt::finish_run(static_cast<int>(code));
}

void OutputDebugStringA(LPCSTR s) {
  glgrade_rt_log("OutputDebugString: %s", s ? s : "");
}

DWORD GetLastError(void) {
  return 0;
}

// A program waiting for a key before it closes: the script gets its chance to run first.
int _getch(void) {
  if (rt::window_open()) rt::pump_waiting_for_input();
  return AUX_ESCAPE;
}
int _getche(void) {
  return _getch();
}
int _kbhit(void) {
  return 0;
}

}  // extern "C"
