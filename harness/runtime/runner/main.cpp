// glgrade-runner: the process the student's code runs in.
//
// Two ways in (load.h). With --tcc, the runner compiles the C sources itself in memory, reports
// "compiled" or "compile_failed" before anything of the student's runs, then opens the window.
// Without, the host starts it before gcc has even begun: it pays OSMesa/llvmpipe start-up, then
// waits on its control pipe for "go <student.so>" and loads that. Either way it then calls the
// program's main (or WinMain). Everything it reports goes through the results channel
// (harness/protocol/channel.h); the host decides the outcome.
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/runtime.h"
#include "load.h"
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
double g_t_start = real_ms(), g_t_compiled = 0, g_t_warm = 0, g_t_go = 0, g_t_loaded = 0;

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
         {{"compile", g_t_compiled ? g_t_compiled - g_t_start : 0.0},
          {"warm_up", g_t_warm - (g_t_compiled ? g_t_compiled : g_t_start)},
          {"waiting_for_build", g_t_go - g_t_warm},
          {"loading", g_t_loaded - g_t_go},
          {"program", real_ms() - g_t_loaded}}}});
}

void finish_run(int exit_code) {
  std::fflush(nullptr);
  std::exit(exit_code);
}

}  // namespace glgrade::rt

namespace {

// A compile that takes this long is not a lab program: the host then runs gcc, whose own box
// and limits give the verdict (an #include of /dev/zero, a huge initialiser...).
constexpr unsigned kTccSeconds = 5;

struct Args {
  std::string script, program = "program", wrap_list;
  bool tcc = false;
  std::vector<std::string> sources, include_dirs;
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    std::string k = argv[i];
    if (k == "--tcc") {
      a.tcc = true;
      continue;
    }
    if (i + 1 >= argc) break;
    std::string v = argv[++i];
    if (k == "--script") a.script = v;
    else if (k == "--program") a.program = v;
    else if (k == "--source") a.sources.push_back(v);
    else if (k == "--include") a.include_dirs.push_back(v);
    else if (k == "--wrap-list") a.wrap_list = v;
  }
  return a;
}

glgrade::runner::Loaded compile_here(const Args& a) {
  alarm(kTccSeconds);  // SIGALRM ends the runner: the host sees no "compiled" and runs gcc
  glgrade::runner::Loaded l =
      glgrade::runner::compile_with_tcc({a.sources, a.include_dirs, a.wrap_list});
  alarm(0);
  g_t_compiled = real_ms();
  if (l.ok)
    rt::send({{"type", "compiled"}, {"compiler", "tcc"}, {"ms", g_t_compiled - g_t_start}});
  else
    rt::send({{"type", "compile_failed"}, {"compiler", "tcc"}, {"diagnostics", l.error}});
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  // Line-buffered before anything can print (constructors run at dlopen): what the program
  // printed survives a crash, as it would on a console.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const Args args = parse_args(argc, argv);
  try {
    if (!args.script.empty()) {
      std::ifstream in(args.script);
      std::stringstream ss;
      ss << in.rdbuf();
      rt::load_script(glgrade::script::parse_text(ss.str()));
    }
  } catch (const std::exception& e) {
    rt::fault("grader", std::string("runner: the host passed a bad script: ") + e.what());
    return 70;
  }

  glgrade::runner::Loaded loaded;
  if (args.tcc) {
    loaded = compile_here(args);
    if (!loaded.ok) {  // the host falls back to gcc, which gives the diagnostics
      std::fflush(nullptr);
      _exit(0);
    }
  }
  rt::warm_up();
  g_t_warm = real_ms();

  if (!args.tcc) {
    std::string line = read_control_line();
    g_t_go = real_ms();
    if (line.rfind("go ", 0) != 0) return 0;  // the host aborted (e.g. a compile error)
    loaded = glgrade::runner::load_shared_object(line.substr(3));
    if (!loaded.ok) {
      rt::fault("program", loaded.error);
      return 1;
    }
  } else {
    g_t_go = g_t_warm;
  }
  on_exit(on_exit_hook, nullptr);
  g_t_loaded = real_ms();

  static char arg0[256];
  std::snprintf(arg0, sizeof arg0, "%s", args.program.c_str());
  static char* argv_[] = {arg0, nullptr};
  static char* envp[] = {nullptr};
  rt::enter_program();
  if (loaded.program.main) {
    loaded.program.main(1, argv_, envp);
  } else if (loaded.program.win_main) {
    static char cmdline[] = "";
    loaded.program.win_main(
        auxGetHWND() ? reinterpret_cast<HINSTANCE>(auxGetHWND()) : nullptr, nullptr, cmdline, 1);
  } else {
    rt::fault("program", "no main function: the program needs main() or WinMain()");
    return 1;
  }
  // The program returned from main: its exit status is not kept (void main has none).
  rt::finish_run(0);
}
