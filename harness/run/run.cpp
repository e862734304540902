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
#include <sstream>

#include "build/compile.h"
#include "build/includes.h"
#include "image_file.h"
#include "results.h"
#include "sandbox/upload.h"
#include "sandbox/verdict.h"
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

json step_json(const sandbox::Result& r) {
  json j = {{"verdict", sandbox::to_string(r.verdict)},
            {"detail", r.detail},
            {"cpu_seconds", r.cpu_seconds},
            {"wall_seconds", r.wall_seconds},
            {"peak_memory_bytes", r.peak_memory_bytes},
            {"memory_accounting", r.memory_accounting},
            {"isolation", r.isolation}};
  if (r.signal)
    j["signal"] = sandbox::signal_name(r.signal);
  else
    j["exit_code"] = r.exit_code;
  return j;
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
           "LP_NUM_THREADS=0", "MESA_SHADER_CACHE_DISABLE=true", "GALLIUM_DRIVER=llvmpipe",
           "MALLOC_ARENA_MAX=2"};
  // Sandboxed, the sandbox puts HOME and TMPDIR on the box's tmpfs; unsandboxed they are ours.
  if (p.isolation == sandbox::Isolation::unsafe_none) {
    s.env.push_back("HOME=" + v.box + "/home");
    s.env.push_back("TMPDIR=" + v.box + "/tmp");
  }
  return s;
}

std::string outcome_of(const sandbox::Result& r, const Results& res) {
  if (res.stuck || r.verdict == sandbox::Verdict::time_limit) return "timed_out";
  if (r.signal) return "crashed";
  if (res.script_done) return "finished";
  return "exited";
}

std::string verdict_of(const sandbox::Result& r, const Results& res, std::string* detail) {
  for (const json& f : res.faults)
    if (f.value("who", "") == "grader") {
      *detail = f.value("message", "");
      return "internal_error";
    }
  if (res.stuck) {
    *detail = res.stuck->value("message", "");
    return "time_limit";
  }
  *detail = r.detail;
  switch (r.verdict) {
    case sandbox::Verdict::ok:
      break;
    case sandbox::Verdict::runtime_error:
      if (!res.faults.empty())
        *detail = res.faults.front().value("message", "");
      else if (r.signal)
        *detail = "the program was killed by " + sandbox::signal_name(r.signal);
      else
        *detail = "the program exited with status " + std::to_string(r.exit_code);
      return "runtime_error";
    default:
      return sandbox::to_string(r.verdict);
  }
  if (!res.faults.empty()) {
    *detail = res.faults.front().value("message", "");
    return "runtime_error";
  }
  if (!res.error.empty()) {
    *detail = "the program corrupted the results channel: " + res.error;
    return "runtime_error";
  }
  return "ok";
}

json captures_json(const Results& res, const std::string& out_dir, json* errors) {
  json caps = json::array();
  for (const Frame& f : res.frames) {
    std::string file = f.name + ".png";
    std::string err = write_png(out_dir + "/" + file, f.width, f.height, f.rgba);
    if (!err.empty()) errors->push_back("writing " + file + ": " + err);
    caps.push_back({{"name", f.name},
                    {"file", file},
                    {"width", f.width},
                    {"height", f.height},
                    {"virtual_ms", f.virtual_ms},
                    {"presented_ms", f.presented_ms},
                    {"frame", f.frame},
                    {"sha256", sha256_hex(f.rgba)},
                    {"state", f.state},
                    {"trace", f.trace}});
  }
  return caps;
}

void program_output(json& j, const sandbox::Result& r) {
  auto out = [&](size_t i, const char* key) {
    std::string text = r.outputs.size() > i ? r.outputs[i].data : "";
    j[key] = text;  // run.json is dumped with invalid UTF-8 replaced
    j[std::string(key) + "_truncated"] = r.outputs.size() > i && r.outputs[i].truncated;
  };
  out(0, "stdout");
  out(1, "stderr");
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
  sandbox::Spec spec = base_spec(v, st.work, o.install, Writes::nothing, o.policy);
  spec.limits = o.limits.run;
  spec.cwd = v.box + "/src";
  spec.outputs = {{1, kProgramOutputCap}, {2, kProgramOutputCap}, {3, kResultsCap}};
  if (st.vrml) {
    spec.argv = {v.vrml, "--script", v.box + "/script.json", st.main_name};
  } else {
    spec.argv = {v.runtime + "/glgrade-runner", "--script", v.box + "/script.json", "--program",
                 st.main_name};
    spec.stdin_pipe = true;
  }

  // The runner starts now, so that llvmpipe's start-up overlaps the compile.
  std::unique_ptr<sandbox::Process> proc = sandbox::start(spec, o.policy);
  double compile_ms = 0;
  if (!st.vrml) {
    const auto tc = std::chrono::steady_clock::now();
    build::Request req{v.box + "/src", st.sources, v.box + "/build/student.so"};
    build::Toolchain tc_view{v.include, v.runtime + "/pch", v.runtime};
    sandbox::Spec cspec = base_spec(v, st.work, o.install, Writes::build_folder, o.policy);
    cspec.limits = o.limits.compile;
    build::Outcome b = build::compile(req, tc_view, cspec, o.policy);
    compile_ms = ms_since(tc);
    j["compile"] = {{"ok", b.ok},
                    {"diagnostics", b.diagnostics},
                    {"diagnostics_truncated", b.diagnostics_truncated},
                    {"step", step_json(b.step)}};
    if (!b.ok) {
      ::close(proc->stdin_fd());  // the runner sees EOF and leaves
      proc->wait();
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
      j["timing"] = {{"compile_ms", compile_ms}, {"total_ms", ms_since(t0)}};
      return j;
    }
    send_go(proc->stdin_fd(), "go " + req.output + "\n");
  }

  const auto tr = std::chrono::steady_clock::now();
  sandbox::Result r = proc->wait();
  const double run_ms = ms_since(tr);
  Results res = parse_results(r.outputs.size() > 2 ? r.outputs[2].data : "");
  std::string detail;
  j["verdict"] = verdict_of(r, res, &detail);
  j["verdict_detail"] = detail;
  j["outcome"] = outcome_of(r, res);
  if (r.signal)
    j["signal"] = sandbox::signal_name(r.signal);
  else
    j["exit_code"] = r.exit_code;
  const auto tw = std::chrono::steady_clock::now();
  json errors = json::array();
  j["captures"] = captures_json(res, o.out_dir, &errors);
  const double writing_ms = ms_since(tw);
  if (res.window) {
    json w = *res.window;
    w.erase("type");
    j["window"] = w;
  }
  const json* last = res.end ? &*res.end : res.script_done ? &*res.script_done : nullptr;
  j["frames_presented"] = last ? last->value("frames_presented", 0) : 0;
  j["virtual_ms"] = last ? last->value("virtual_ms", 0.0) : 0.0;
  if (res.end && res.end->contains("trace"))
    j["trace"] = (*res.end)["trace"];
  else if (!res.frames.empty())
    j["trace"] = res.frames.back().trace;
  else
    j["trace"] = json::object();
  j["logs"] = res.logs;
  if (!res.error.empty()) j["results_channel_error"] = res.error;
  if (r.outputs.size() > 2 && r.outputs[2].truncated) errors.push_back("results channel truncated");
  if (!errors.empty()) j["host_errors"] = errors;
  program_output(j, r);
  j["run"] = step_json(r);
  j["timing"] = {{"staging_ms", staging_ms},
                 {"compile_ms", compile_ms},
                 {"run_ms", run_ms},
                 {"writing_ms", writing_ms},
                 {"total_ms", ms_since(t0)}};
  if (res.end && (*res.end).contains("runner_ms"))
    j["timing"]["runner_ms"] = (*res.end)["runner_ms"];
  return j;
}

}  // namespace glgrade::run
