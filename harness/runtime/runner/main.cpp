// glgrade-runner: the process the student's code runs in.
//
// It pays OSMesa/llvmpipe start-up first, then waits on its control pipe for its program (one
// "program {json}" line, below). Two ways in (load.h): tcc compiles the C sources in memory and
// the runner reports "compiled" or "compile_failed" before anything of the student's runs; or it
// loads the student.so gcc built. Then it calls the program's main (or WinMain). Everything it
// reports goes through the results channel (harness/protocol/channel.h); the host decides the
// outcome.
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "common/box_server.h"
#include "common/mesa_cache.h"
#include "common/read_file.h"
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
// Each phase lasts from the end of the one before (the first from the runner's start).
double g_mark = real_ms();
nlohmann::json g_phases = nlohmann::json::object();
double phase(const char* name) {
  const double now = real_ms(), ms = now - g_mark;
  g_phases[name] = ms;
  g_mark = now;
  return ms;
}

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
  while (line.size() < (64 << 10)) {  // sources, include folders and renames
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
        {"trace", trace::summary_json()},
        // A pooled runner's warm_up and wait come before its program is known.
        {"runner_ms", (phase("program"), g_phases)}});
}

void finish_run(int exit_code) {
  std::fflush(nullptr);
  glgrade::wait_for_mesa_cache_writes();
  std::exit(exit_code);
}

}  // namespace glgrade::rt

namespace {

// A compile that takes this long is not a lab program: the host then runs gcc, whose own box
// and limits give the verdict (an #include of /dev/zero, a huge initialiser...).
constexpr unsigned kTccSeconds = 5;

// What to run: one line "program {json}" on stdin, the host's own (the student's code has not
// run yet). The host writes it at once for tcc, after the compile for gcc, and when a run takes
// the runner for a pooled one (--warm); the runner has made its context meanwhile.
struct Args {
  std::string script, program = "program", wrap_list, so;
  bool tcc = false;
  std::vector<std::string> sources, include_dirs, renames;
};

// False when the host wrote something else or closed the pipe: a compile error, the pool closing.
bool read_program_line(const std::string& line, Args* a) {
  if (line.rfind("program ", 0) != 0) return false;
  nlohmann::json j = nlohmann::json::parse(line.substr(8), nullptr, false);
  if (!j.is_object()) return false;
  a->tcc = j.value("tcc", false);
  a->script = j.value("script", "");
  a->program = j.value("program", "program");
  a->wrap_list = j.value("wrap_list", "");
  a->so = j.value("so", "");
  a->sources = j.value("sources", std::vector<std::string>{});
  a->include_dirs = j.value("include", std::vector<std::string>{});
  a->renames = j.value("renames", std::vector<std::string>{});
  return true;
}

bool load_script(const Args& a) {
  if (a.script.empty()) return true;
  try {
    rt::load_script(glgrade::script::parse_text(
        glgrade::read_file(a.script, glgrade::script::kMaxScriptBytes)));
    return true;
  } catch (const std::exception& e) {
    rt::fault("grader", std::string("runner: the host passed a bad script: ") + e.what());
    return false;
  }
}

glgrade::runner::Loaded compile_here(const Args& a, const std::string& prefix) {
  alarm(kTccSeconds);  // SIGALRM ends the runner: the host sees no "compiled" and runs gcc
  glgrade::runner::Loaded l = glgrade::runner::compile_with_tcc(
      {a.sources, a.include_dirs, a.wrap_list, a.renames, prefix});
  alarm(0);
  const double ms = phase("compile");
  if (l.ok)
    rt::send({{"type", "compiled"}, {"compiler", "tcc"}, {"ms", ms}});
  else
    rt::send({{"type", "compile_failed"}, {"compiler", "tcc"}, {"diagnostics", l.error}});
  if (!l.ok) {  // the host falls back to gcc, which gives the diagnostics
    std::fflush(nullptr);
    _exit(0);
  }
  return l;
}

}  // namespace

// glgrade-runner [--warm|--serve --include DIR]: --warm for a pooled runner, which also
// compiles the prefix header once while it waits; --serve for a served box's server
// (common/box_server.h), whose children make their context after the fork, each its own.
int main(int argc, char** argv) {
  // Line-buffered before anything can print (constructors run at dlopen): what the program
  // printed survives a crash, as it would on a console.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const bool pooled = argc == 4 && !std::strcmp(argv[2], "--include") &&
                      (!std::strcmp(argv[1], "--warm") || !std::strcmp(argv[1], "--serve"));
  const bool served = pooled && !std::strcmp(argv[1], "--serve");
  const std::string tcc_prefix = glgrade::runner::tcc_prefix_of(argv[0]);
  if (pooled) glgrade::runner::warm_up_tcc({argv[3]}, tcc_prefix);
  std::string line;
  // Everything that does not depend on the program. A served box's server makes the context
  // its children start from (common/mesa_cache.h); a box that writes the shader cache, whose
  // writer no child may share, leaves it to each child.
  const bool shared_context = served && !glgrade::box_writes_mesa_cache();
  if (shared_context) {
    rt::warm_up();
    std::string why;
    if (!glgrade::share_mesa_with_children(&why)) {
      std::fprintf(stderr, "glgrade-runner --serve: cannot share its context: %s\n", why.c_str());
      return 70;
    }
  }
  if (served) {
    line = glgrade::serve_runs();
    g_mark = real_ms();
    if (shared_context) glgrade::adopt_mesa_after_fork();
  }
  if (!shared_context) rt::warm_up();
  phase("warm_up");
  if (!served) line = read_control_line();
  Args args;
  if (!read_program_line(line, &args)) return 0;
  phase("waiting_for_program");
  if (!load_script(args)) return 70;
  glgrade::runner::Loaded loaded;
  if (args.tcc) {
    loaded = compile_here(args, tcc_prefix);
  } else {
    loaded = glgrade::runner::load_shared_object(args.so);
    if (!loaded.ok) {
      rt::fault("program", loaded.error);
      return 1;
    }
    phase("loading");
  }
  on_exit(on_exit_hook, nullptr);

  static char arg0[256];
  std::snprintf(arg0, sizeof arg0, "%s", args.program.c_str());
  static char* argv_[] = {arg0, nullptr};
  static char* envp[] = {nullptr};
  rt::enter_program();
  if (loaded.program.main) {
    loaded.program.main(1, argv_, envp);
  } else if (loaded.program.win_main) {
    static char cmdline[] = "";
    loaded.program.win_main(auxGetHWND() ? reinterpret_cast<HINSTANCE>(auxGetHWND()) : nullptr,
                            nullptr, cmdline, 1);
  } else {
    rt::fault("program", "no main function: the program needs main() or WinMain()");
    return 1;
  }
  // The program returned from main: its exit status is not kept (void main has none).
  rt::finish_run(0);
}
