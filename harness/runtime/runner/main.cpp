// glgrade-runner: the process the student's code runs in.
//
// Started by the host before the student's code is even compiled, it pays OSMesa/llvmpipe
// start-up first, then waits on its control pipe for "go <student.so>", loads the student's
// shared object, and calls its main (or WinMain). Everything it reports goes through the
// results channel (harness/protocol/channel.h); the host decides the outcome.
#include <dlfcn.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "core/runtime.h"
#include "trace/trace.h"

namespace rt = glgrade::rt;

namespace {

bool g_end_sent = false;

// Real (not virtual) time of the runner's phases, reported in "end" for the benchmarks' split.
double real_ms() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}
double g_t_start = real_ms(), g_t_warm = 0, g_t_go = 0, g_t_loaded = 0;

// Registered before the student's code is loaded, so it runs after the program's own atexit
// handlers; it then leaves at once: Mesa's and LLVM's teardown would cost tens of milliseconds
// per run and show nothing.
void on_exit_hook(int status, void*) {
  rt::send_end();
  std::fflush(nullptr);
  _exit(status);
}

std::string read_control_line() {
  std::string line;
  char c;
  while (line.size() < 4096) {
    ssize_t n = ::read(0, &c, 1);
    if (n <= 0 || c == '\n') break;
    line += c;
  }
  return line;
}

using MainFn = int (*)(int, char**, char**);
using WinMainFn = int (*)(HINSTANCE, HINSTANCE, LPSTR, int);

// The build renames main to glgrade_user_main (so `void main` is valid C++ too); in C++ it keeps
// C++ linkage, so its mangled name depends on the parameters.
MainFn find_main(void* h) {
  static const char* names[] = {
      "glgrade_user_main",          "_Z17glgrade_user_mainv",       "_Z17glgrade_user_mainiPPc",
      "_Z17glgrade_user_mainiPPKc", "_Z17glgrade_user_mainiPPcS0_", "_Z17glgrade_user_mainiPKPc"};
  for (const char* n : names)
    if (void* p = dlsym(h, n)) return reinterpret_cast<MainFn>(p);
  return nullptr;
}

}  // namespace

namespace glgrade::rt {

void send_end() {
  if (g_end_sent) return;
  g_end_sent = true;
  send({{"type", "end"},
        {"virtual_ms", now_ms()},
        {"frames_presented", frames_presented()},
        {"trace", {{"calls", trace::calls_json()}, {"begin_modes", trace::begin_modes_json()}}},
        {"runner_ms",
         {{"warm_up", g_t_warm - g_t_start},
          {"waiting_for_build", g_t_go - g_t_warm},
          {"loading", g_t_loaded - g_t_go},
          {"program", real_ms() - g_t_loaded}}}});
}

void finish_run(int exit_code) {
  std::fflush(nullptr);
  std::exit(exit_code);
}

}  // namespace glgrade::rt

int main(int argc, char** argv) {
  // Line-buffered before anything can print (constructors run at dlopen): what the program
  // printed survives a crash, as it would on a console.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::string script_path, program = "program";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--script"))
      script_path = argv[i + 1];
    else if (!std::strcmp(argv[i], "--program"))
      program = argv[i + 1];
  }
  try {
    if (!script_path.empty()) {
      std::ifstream in(script_path);
      std::stringstream ss;
      ss << in.rdbuf();
      rt::load_script(glgrade::script::parse_text(ss.str()));
    }
  } catch (const std::exception& e) {
    rt::fault("grader", std::string("runner: the host passed a bad script: ") + e.what());
    return 70;
  }

  rt::warm_up();
  g_t_warm = real_ms();

  std::string line = read_control_line();
  g_t_go = real_ms();
  if (line.rfind("go ", 0) != 0) return 0;  // the host aborted (e.g. a compile error)
  std::string so = line.substr(3);

  void* h = dlopen(so.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!h) {
    rt::fault("program", std::string("the program could not be loaded: ") + dlerror());
    return 1;
  }
  on_exit(on_exit_hook, nullptr);
  g_t_loaded = real_ms();

  static char arg0[256];
  std::snprintf(arg0, sizeof arg0, "%s", program.c_str());
  static char* args[] = {arg0, nullptr};
  static char* envp[] = {nullptr};
  rt::enter_program();
  if (MainFn m = find_main(h)) {
    m(1, args, envp);
  } else if (void* w = dlsym(h, "WinMain")) {
    static char cmdline[] = "";
    reinterpret_cast<WinMainFn>(w)(
        auxGetHWND() ? reinterpret_cast<HINSTANCE>(auxGetHWND()) : nullptr, nullptr, cmdline, 1);
  } else {
    rt::fault("program", "no main function: the program needs main() or WinMain()");
    return 1;
  }
  // The program returned from main: its exit status is not kept (void main has none).
  rt::finish_run(0);
}
