#include "run.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "build/compile.h"
#include "build/includes.h"
#include "report.h"
#include "results.h"
#include "sandbox/upload.h"
#include "staging.h"

namespace glgrade::run {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr size_t kProgramOutputCap = 64 << 10;
constexpr size_t kResultsCap = 512ull << 20;

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The paths every step uses, as the step sees them.
struct View {
  std::string box, runtime, include, vrml;
};

View view_for(const sandbox::Policy& p, const std::string& work, const Install& in) {
  if (p.isolation == sandbox::Isolation::unsafe_none)
    return {work, in.runtime_dir, in.include_dir, in.vrml_renderer};
  return {"/box", "/glgrade/runtime", "/glgrade/include", "/glgrade/vrml/glgrade-vrml"};
}

// What the step may write: the compile writes student.so into build/, the run writes nothing
// of the work folder. Writable space is otherwise the box's own size-limited tmpfs (/tmp, with
// HOME in it), so a program filling the disk fills only that.
enum class Writes { build_folder, nothing };

sandbox::Spec base_spec(const View& v, const std::string& work, const Install& in, Writes w,
                        const sandbox::Policy& p) {
  sandbox::Spec s;
  s.binds = {{work, "/box", false}};
  if (w == Writes::build_folder) s.binds.push_back({work + "/build", "/box/build", true});
  s.binds.push_back({in.runtime_dir, "/glgrade/runtime", false});
  s.binds.push_back({in.include_dir, "/glgrade/include", false});
  if (!in.vrml_renderer.empty())
    s.binds.push_back({fs::path(in.vrml_renderer).parent_path().string(), "/glgrade/vrml", false});
  s.env = {"PATH=/usr/bin:/bin", "LANG=C.UTF-8", "LC_ALL=C.UTF-8",
           // llvmpipe: rasterise on the program's own thread (deterministic, few threads),
           // no shader cache on disk, small malloc arenas (it dies under a tight address space).
           // GALLIVM_PERF=nopt skips LLVM's IR passes on each shader variant: the JIT was most of
           // a lab program's run (65 -> 42 ms for patrat.c), and all 71 reference C programs
           // draw byte-identical frames with and without it (bench/run/README.md).
           "LP_NUM_THREADS=0", "MESA_SHADER_CACHE_DISABLE=true", "GALLIUM_DRIVER=llvmpipe",
           "GALLIVM_PERF=nopt", "MALLOC_ARENA_MAX=2"};
  // Sandboxed, the sandbox puts HOME and TMPDIR on the box's tmpfs; unsandboxed they are ours.
  if (p.isolation == sandbox::Isolation::unsafe_none) {
    s.env.push_back("HOME=" + v.box + "/home");
    s.env.push_back("TMPDIR=" + v.box + "/tmp");
  }
  return s;
}

// The runner may already be gone (it crashed at start-up, or a limit killed it): the write
// must not raise SIGPIPE in the host, and the runner's result then says what happened.
void send_go(int fd, const std::string& line) {
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  bool broke = ::write(fd, line.data(), line.size()) < 0 && errno == EPIPE;
  if (broke) {
    timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);  // consume the pending SIGPIPE
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  ::close(fd);
}

sandbox::Spec runner_spec(const View& v, const Staged& st, const Options& o) {
  sandbox::Spec spec = base_spec(v, st.work, o.install, Writes::nothing, o.policy);
  spec.limits = o.limits.run;
  spec.cwd = v.box + "/src";
  spec.outputs = {{1, kProgramOutputCap}, {2, kProgramOutputCap}, {3, kResultsCap}};
  return spec;
}

json compile_failure(json j, const build::Outcome& b, double compile_ms, double total_ms) {
  std::string verdict = "compile_error", detail = "the program did not compile";
  switch (b.step.verdict) {
    case sandbox::Verdict::time_limit:
      verdict = "compile_timeout";
      detail = b.step.detail;
      break;
    case sandbox::Verdict::internal_error:
      verdict = "internal_error";
      detail = b.step.detail;
      break;
    case sandbox::Verdict::security_violation:
    case sandbox::Verdict::memory_limit:
    case sandbox::Verdict::output_limit:
      verdict = sandbox::to_string(b.step.verdict);
      detail = "while compiling: " + b.step.detail;
      break;
    default:
      break;
  }
  j["verdict"] = verdict;
  j["verdict_detail"] = detail;
  j["outcome"] = "not_run";
  j["captures"] = json::array();
  j["timing"] = {{"compile_ms", compile_ms}, {"total_ms", total_ms}};
  return j;
}

void add_timing(json& j, const Results& res, json timing) {
  if (res.end && res.end->contains("runner_ms")) timing["runner_ms"] = (*res.end)["runner_ms"];
  j["timing"] = std::move(timing);
}

// A whole run of a --tcc runner: it compiles, then runs. Empty if tcc did not build the program
// (then `why` says what tcc said, or how the runner ended before it said anything).
std::optional<json> run_with_tcc(json j, const Staged& st, const View& v, const Options& o,
                                 double staging_ms, std::chrono::steady_clock::time_point t0,
                                 std::string* why) {
  sandbox::Spec spec = runner_spec(v, st, o);
  spec.argv = {v.runtime + "/glgrade-runner", "--tcc", "--script", v.box + "/script.json",
               "--program", st.main_name, "--include", v.include, "--wrap-list",
               v.runtime + "/wrap.rsp"};
  for (const std::string& s : st.sources) {
    spec.argv.push_back("--source");
    spec.argv.push_back(s);
  }
  const auto tr = std::chrono::steady_clock::now();
  sandbox::Result r = sandbox::run(spec, o.policy);
  const double run_ms = ms_since(tr);
  Results res = parse_results(r.outputs.size() > 2 ? r.outputs[2].data : "");
  if (!res.compile || res.compile->value("type", "") != "compiled") {
    if (res.compile)
      *why = res.compile->value("diagnostics", "");
    else
      *why = std::string("the in-memory compile did not finish: ") + sandbox::to_string(r.verdict) +
             (r.detail.empty() ? "" : " (" + r.detail + ")");
    return std::nullopt;
  }
  const double compile_ms = res.compile->value("ms", 0.0);
  j["compile"] = {{"ok", true}, {"compiler", "tcc"}, {"diagnostics", ""}, {"ms", compile_ms}};
  const double writing_ms = report_run(j, r, res, o.out_dir);
  add_timing(j, res,
             {{"staging_ms", staging_ms},
              {"compile_ms", compile_ms},
              {"run_ms", run_ms},
              {"writing_ms", writing_ms},
              {"total_ms", ms_since(t0)}});
  return j;
}

// gcc/g++ in the compile box while the runner starts in its own, then "go".
json run_with_gcc(json j, const Staged& st, const View& v, const Options& o, double staging_ms,
                  std::chrono::steady_clock::time_point t0) {
  sandbox::Spec spec = runner_spec(v, st, o);
  spec.argv = {v.runtime + "/glgrade-runner", "--script", v.box + "/script.json", "--program",
               st.main_name};
  spec.stdin_pipe = true;
  // The runner starts now, so that llvmpipe's start-up overlaps the compile.
  std::unique_ptr<sandbox::Process> proc = sandbox::start(spec, o.policy);
  const auto tc = std::chrono::steady_clock::now();
  build::Request req{v.box + "/src", st.sources, v.box + "/build/student.so"};
  build::Toolchain tc_view{v.include, v.runtime + "/pch", v.runtime};
  sandbox::Spec cspec = base_spec(v, st.work, o.install, Writes::build_folder, o.policy);
  cspec.limits = o.limits.compile;
  build::Outcome b = build::compile(req, tc_view, cspec, o.policy);
  const double compile_ms = ms_since(tc);
  json& c = j["compile"];
  c["ok"] = b.ok;
  c["compiler"] = "gcc";
  c["diagnostics"] = b.diagnostics;
  c["diagnostics_truncated"] = b.diagnostics_truncated;
  c["step"] = step_json(b.step);
  if (!b.ok) {
    ::close(proc->stdin_fd());  // the runner sees EOF and leaves
    proc->wait();
    return compile_failure(std::move(j), b, compile_ms, ms_since(t0));
  }
  send_go(proc->stdin_fd(), "go " + req.output + "\n");
  const auto tr = std::chrono::steady_clock::now();
  sandbox::Result r = proc->wait();
  const double run_ms = ms_since(tr);
  Results res = parse_results(r.outputs.size() > 2 ? r.outputs[2].data : "");
  const double writing_ms = report_run(j, r, res, o.out_dir);
  add_timing(j, res,
             {{"staging_ms", staging_ms},
              {"compile_ms", compile_ms},
              {"run_ms", run_ms},
              {"writing_ms", writing_ms},
              {"total_ms", ms_since(t0)}});
  return j;
}

json run_vrml(json j, const Staged& st, const View& v, const Options& o, double staging_ms,
              std::chrono::steady_clock::time_point t0) {
  sandbox::Spec spec = runner_spec(v, st, o);
  spec.argv = {v.vrml, "--script", v.box + "/script.json", st.main_name};
  const auto tr = std::chrono::steady_clock::now();
  sandbox::Result r = sandbox::run(spec, o.policy);
  const double run_ms = ms_since(tr);
  Results res = parse_results(r.outputs.size() > 2 ? r.outputs[2].data : "");
  const double writing_ms = report_run(j, r, res, o.out_dir);
  add_timing(j, res,
             {{"staging_ms", staging_ms},
              {"compile_ms", 0.0},
              {"run_ms", run_ms},
              {"writing_ms", writing_ms},
              {"total_ms", ms_since(t0)}});
  return j;
}

}  // namespace

StepLimits::StepLimits() {
  compile.cpu_seconds = 20;
  compile.wall_seconds = 30;
  compile.memory_bytes = 1024ull << 20;
  compile.processes = 32;
  run.cpu_seconds = 10;
  run.wall_seconds = 20;
  run.memory_bytes = 512ull << 20;
  run.processes = 32;
}

json run(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Staged st = stage(o.files, o.install.include_dir);  // throws InputError
  const double staging_ms = ms_since(t0);
  if (o.compiler == build::Compiler::tcc && !st.vrml && !st.tcc_unsuitable.empty())
    throw InputError("--compiler tcc cannot build this submission: " + st.tcc_unsuitable);
  fs::create_directories(o.out_dir);

  json j;
  j["program"] = st.main_name;
  j["files"] = st.names;
  j["kind"] = st.vrml ? "vrml" : "glaux";
  j["script"] = script::to_json(o.script);
  j["include_fixes"] = st.include_fixes;
  {
    std::ofstream s(st.work + "/script.json");
    s << script::to_json(o.script).dump();
  }
  const View v = view_for(o.policy, st.work, o.install);
  if (st.vrml) return run_vrml(std::move(j), st, v, o, staging_ms, t0);

  std::string tcc_said = st.tcc_unsuitable;
  if (o.compiler != build::Compiler::gcc && st.tcc_unsuitable.empty()) {
    if (auto done = run_with_tcc(j, st, v, o, staging_ms, t0, &tcc_said)) return *done;
    if (o.compiler == build::Compiler::tcc) {
      j["compile"] = {{"ok", false}, {"compiler", "tcc"}, {"diagnostics", tcc_said}};
      j["verdict"] = "compile_error";
      j["verdict_detail"] = "the program did not compile";
      j["outcome"] = "not_run";
      j["captures"] = json::array();
      j["timing"] = {{"total_ms", ms_since(t0)}};
      return j;
    }
  }
  // Why gcc builds it: recorded, so that what tcc cannot take is visible in the results.
  if (o.compiler != build::Compiler::gcc) j["compile"]["not_tcc"] = tcc_said;
  return run_with_gcc(std::move(j), st, v, o, staging_ms, t0);
}

}  // namespace glgrade::run
