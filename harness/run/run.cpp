#include "run.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "build/compile.h"
#include "build/includes.h"
#include "build/renames.h"
#include "pool.h"
#include "report.h"
#include "results.h"
#include "sandbox/upload.h"
#include "shared_build.h"
#include "staging.h"
#include "steps.h"

namespace glgrade::run {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The program did not get to run.
json not_run(json j, const std::string& verdict, const std::string& detail, json timing) {
  j["verdict"] = verdict;
  j["verdict_detail"] = detail;
  j["outcome"] = "not_run";
  j["captures"] = json::array();
  j["timing"] = std::move(timing);
  return j;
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
  return not_run(std::move(j), verdict, detail,
                 {{"compile_ms", compile_ms}, {"total_ms", total_ms}});
}

// The run's account (report.h) and the host's time split.
json finish(json j, const sandbox::Result& r, const Results& res, const Options& o,
            double staging_ms, double compile_ms, double run_ms,
            std::chrono::steady_clock::time_point t0) {
  const double writing_ms = report_run(j, r, res, o.out_dir, o.known_pngs);
  if (o.frames) *o.frames = res.frames;
  json timing = {{"staging_ms", staging_ms},
                 {"compile_ms", compile_ms},
                 {"run_ms", run_ms},
                 {"writing_ms", writing_ms},
                 {"total_ms", ms_since(t0)}};
  if (res.end && res.end->contains("runner_ms")) timing["runner_ms"] = (*res.end)["runner_ms"];
  j["timing"] = std::move(timing);
  return j;
}

// The runner's "program" line (runner/main.cpp) for this submission.
std::string program_line(bool tcc, const Staged& st, const View& v, const std::string& so) {
  json p = {{"tcc", tcc},
            {"sources", st.sources},
            {"include", {v.include}},
            {"wrap_list", v.runtime + "/wrap.rsp"},
            {"script", v.box + "/script.json"},
            {"program", st.main_name},
            {"renames", st.renames},
            {"so", so}};
  return "program " + p.dump();
}

// Who runs a run's program lines: a runner started ahead of time (for one program), a served
// box (any number, one after the other), or a runner started for it. A served box that does
// not answer hands the line to a runner started then, which gives the verdict it always would.
class ProgramRunner {
 public:
  ProgramRunner(WarmRunner* warm, const Staged& st, const View& v, const Options& o)
      : warm_(warm), st_(st), v_(v), o_(o) {}

  // Starts a runner now when there is none, so that llvmpipe's start-up overlaps a compile.
  void start_early() {
    if (!warm_ && !started_) start();
  }

  sandbox::Result run(const std::string& line) {
    if (warm_ && warm_->served) {
      if (std::optional<sandbox::Result> r = warm_->served->serve(line, o_.limits.run)) {
        kind_ = "served";
        return *std::move(r);
      }
      warm_ = nullptr;
    }
    sandbox::Process* proc = nullptr;
    if (warm_ && warm_->proc) {
      // Started with the pool's limits; this run's may be tighter (grade: the reference's CPU).
      warm_->proc->lower_cpu_limit(o_.limits.run.cpu_seconds);
      warm_->proc->restart_wall_clock();  // a pooled runner's wall clock starts now
      proc = warm_->proc.get();
      kind_ = "pooled";
    } else {
      if (!started_) start();
      proc = started_.get();
      kind_ = "started";
    }
    send_line(*proc, line + "\n");
    sandbox::Result r = proc->wait();
    used_one_program_ = true;
    return r;
  }

  // No program is coming (gcc's compile failed): a runner waiting for one ends.
  void discard() {
    sandbox::Process* proc = warm_ && warm_->proc ? warm_->proc.get() : started_.get();
    if (!proc || used_one_program_) return;
    proc->close_stdin();  // the runner sees EOF and leaves
    proc->wait();
  }

  // Whether it can run another line (a served box can; a one-program runner, once used, not).
  bool runs_again() const { return !used_one_program_; }
  const char* kind() const { return kind_; }

 private:
  void start() {
    sandbox::Spec spec =
        runner_spec(v_, st_.work, o_.install, o_.policy, o_.limits.run, o_.shader_cache);
    spec.argv = {v_.runtime + "/glgrade-runner"};
    spec.stdin_pipe = true;
    started_ = sandbox::start(spec, o_.policy);
  }

  WarmRunner* warm_;
  const Staged& st_;
  const View& v_;
  const Options& o_;
  std::unique_ptr<sandbox::Process> started_;
  bool used_one_program_ = false;
  const char* kind_ = "started";
};

// A whole run of a tcc-compiling runner: it compiles, then runs. Empty if tcc did not build the
// program (then `why` says what tcc said, or how the runner ended before it said anything).
std::optional<json> run_with_tcc(json j, const Staged& st, const View& v, const Options& o,
                                 ProgramRunner& runner, double staging_ms,
                                 std::chrono::steady_clock::time_point t0, std::string* why) {
  const auto tr = std::chrono::steady_clock::now();
  sandbox::Result r = runner.run(program_line(true, st, v, ""));
  const double run_ms = ms_since(tr);
  Results res = parse_results(r.outputs.size() > 2 ? r.outputs[2].data : "");
  if (!res.compile || res.compile->value("type", "") != "compiled") {
    if (res.compile)
      *why = st.for_student(
          build::tidy_diagnostics(res.compile->value("diagnostics", ""), {v.include, v.runtime}));
    else
      *why = std::string("the in-memory compile did not finish: ") + sandbox::to_string(r.verdict) +
             (r.detail.empty() ? "" : " (" + r.detail + ")");
    return std::nullopt;
  }
  const double compile_ms = res.compile->value("ms", 0.0);
  j["compile"] = {{"ok", true}, {"compiler", "tcc"}, {"diagnostics", ""}, {"ms", compile_ms}};
  j["runner"] = runner.kind();
  return finish(std::move(j), r, res, o, staging_ms, compile_ms, run_ms, t0);
}

// The runner gets the .so that is in the build folder now (`so`, its path in the box).
json run_built(json j, const Staged& st, const View& v, const Options& o, ProgramRunner& runner,
               const std::string& so, double staging_ms, double compile_ms,
               std::chrono::steady_clock::time_point t0) {
  const auto tr = std::chrono::steady_clock::now();
  sandbox::Result r = runner.run(program_line(false, st, v, so));
  j["runner"] = runner.kind();
  const double run_ms = ms_since(tr);
  Results res = parse_results(r.outputs.size() > 2 ? r.outputs[2].data : "");
  return finish(std::move(j), r, res, o, staging_ms, compile_ms, run_ms, t0);
}

// gcc/g++ in the compile box (or the grade's first build placed again: shared_build.h), then
// the runner gets the .so: a pooled or served one, or one started here before the compile so
// that llvmpipe's start-up overlaps it.
json run_with_gcc(json j, const Staged& st, const View& v, const Options& o,
                  ProgramRunner& runner, double staging_ms,
                  std::chrono::steady_clock::time_point t0) {
  runner.start_early();
  const auto tc = std::chrono::steady_clock::now();
  build::Request req{v.box + "/src", st.sources, v.box + "/build/student.so"};
  if (o.shared_build) {
    if (std::optional<json> placed = place_build(*o.shared_build, st.work)) {
      j["compile"] = *std::move(placed);
      return run_built(std::move(j), st, v, o, runner, req.output, staging_ms, ms_since(tc), t0);
    }
  }
  if (!st.renames.empty()) {
    std::ofstream(st.work + "/" + build::kRenamesHeader) << build::renames_header(st.renames);
    req.renames = v.box + "/" + build::kRenamesHeader;
  }
  build::Toolchain tc_view{v.include, v.runtime + "/pch", v.runtime};
  sandbox::Spec cspec = base_spec(v, st.work, o.install, Writes::build_folder, o.policy);
  cspec.limits = o.limits.compile;
  build::Outcome b = build::compile(req, tc_view, cspec, o.policy);
  const double compile_ms = ms_since(tc);
  json& c = j["compile"];
  c["ok"] = b.ok;
  c["compiler"] = "gcc";
  c["diagnostics"] = st.for_student(b.diagnostics);
  c["diagnostics_truncated"] = b.diagnostics_truncated;
  c["step"] = step_json(b.step);
  if (!b.ok) {
    runner.discard();
    return compile_failure(std::move(j), b, compile_ms, ms_since(t0));
  }
  if (o.shared_build) keep_build(*o.shared_build, st.work, c);
  return run_built(std::move(j), st, v, o, runner, req.output, staging_ms, compile_ms, t0);
}

// glgrade-vrml: in the pool's served box when there is one, else in a box of its own (also when
// the served box did not answer).
json run_vrml(json j, const Staged& st, const View& v, const Options& o, WarmRunner* served,
              double staging_ms, std::chrono::steady_clock::time_point t0) {
  const auto tr = std::chrono::steady_clock::now();
  std::optional<sandbox::Result> r;
  if (served && served->served) {
    const json request = {{"script", v.box + "/script.json"}, {"scene", st.main_name}};
    r = served->served->serve("vrml " + request.dump(), o.limits.run);
  }
  j["runner"] = r ? "served" : "started";
  if (!r) {
    sandbox::Spec spec =
        runner_spec(v, st.work, o.install, o.policy, o.limits.run, o.shader_cache);
    spec.argv = {v.vrml, "--script", v.box + "/script.json", st.main_name};
    r = sandbox::run(spec, o.policy);
  }
  const double run_ms = ms_since(tr);
  Results res = parse_results(r->outputs.size() > 2 ? r->outputs[2].data : "");
  return finish(std::move(j), *r, res, o, staging_ms, 0.0, run_ms, t0);
}

// The output folder, made (with its parents) and tried with a file, before anything runs: one
// that cannot be made or written is the caller's input, not a fault of the grader.
void prepare_out_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("--out " + dir + ": cannot create the folder: " + ec.message());
  std::string probe = dir + "/.glgrade-write-test-XXXXXX";
  int fd = ::mkstemp(probe.data());
  if (fd < 0)
    throw InputError("--out " + dir + ": cannot write into the folder: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

StepLimits::StepLimits() {
  compile.cpu_seconds = 20;
  compile.wall_seconds = 30;
  compile.memory_bytes = 1024ull << 20;
  compile.processes = 32;
  // The slowest reference run takes 0.6 s of CPU (lab07/app3-sleep's runner, start-up
  // included): 5 s leaves a student's slower program 8 times that, and a program that loops
  // holds a worker (and a core) for 5 s instead of 10 — at a deadline, 20 loopers in 1000
  // hand-ins took 200 of the 2-core machine's seconds. A grade narrows it per scenario from the
  // reference's own CPU (grade::scenario_cpu_limit).
  run.cpu_seconds = 5;
  run.wall_seconds = 10;
  // A busy machine's CPU goes first to whoever asks a service for an answer (an HTTP thread,
  // `glgrade` itself), then to the programs: they take every cycle left, among themselves equally.
  compile.cpu_weight = run.cpu_weight = 10;
  run.memory_bytes = 512ull << 20;
  run.processes = 32;
}

json run(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool scene = std::any_of(o.files.begin(), o.files.end(),
                                 [](const std::string& f) { return build::extension(f) == "wrl"; });
  prepare_out_dir(o.out_dir);  // InputError
  // A pooled runner made its context, and so opened its shader cache, before it was taken; a
  // served box's environment names the cache its children will open.
  const bool pooled = o.pool && o.pool->shader_cache() == o.shader_cache;
  std::unique_ptr<WarmRunner> warm =
      !pooled ? nullptr : scene ? o.pool->take_vrml() : o.pool->take();
  // A served box goes back to the pool when the run is over (after `st`, declared below, is
  // gone), its folder emptied whatever happened; a folder that will not empty retires the box.
  struct GiveBack {
    RunnerPool* pool;
    std::unique_ptr<WarmRunner>& w;
    ~GiveBack() {
      if (w && w->served && empty_work_dir(w->work)) pool->give_back(std::move(w));
    }
  } give_back{o.pool, warm};
  Staged st = stage(o.files, o.install.include_dir, warm ? warm->work : "");  // InputError
  if (warm && warm->served)
    st.owns_folder = false;  // the box's own, used again
  else if (warm)
    warm->work.clear();  // the Staged owns the folder now
  const double staging_ms = ms_since(t0);
  if (o.compiler == build::Compiler::tcc && !st.vrml && !st.tcc_unsuitable.empty())
    throw InputError("--compiler tcc cannot build this submission: " + st.tcc_unsuitable);

  json j;
  j["program"] = st.student_name(st.main_name);
  json files = json::array();
  for (const auto& n : st.file_names) files.push_back(n.student);
  j["files"] = files;
  j["file_names"] = st.file_names_json();
  j["kind"] = st.vrml ? "vrml" : "glaux";
  j["script"] = script::to_json(o.script);
  j["include_fixes"] = st.include_fixes;
  j["renames"] = st.renames;
  {
    std::ofstream s(st.work + "/script.json");
    s << script::to_json(o.script).dump();
  }
  const View v = view_for(o.policy, st.work, o.install);
  // `warm` is of the renderer the files ask for: stage() takes a scene as `scene` does.
  if (st.vrml) return run_vrml(std::move(j), st, v, o, warm.get(), staging_ms, t0);

  std::string tcc_said = st.tcc_unsuitable;
  std::optional<ProgramRunner> runner;
  runner.emplace(warm.get(), st, v, o);
  if (o.compiler != build::Compiler::gcc && st.tcc_unsuitable.empty()) {
    if (auto done = run_with_tcc(j, st, v, o, *runner, staging_ms, t0, &tcc_said)) return *done;
    // A one-program runner has ended: gcc's build goes to a runner of its own. A served box
    // takes it too.
    if (!runner->runs_again()) runner.emplace(nullptr, st, v, o);
    if (o.compiler == build::Compiler::tcc) {
      j["compile"] = {{"ok", false}, {"compiler", "tcc"}, {"diagnostics", tcc_said}};
      return not_run(std::move(j), "compile_error", "the program did not compile",
                     {{"total_ms", ms_since(t0)}});
    }
  }
  // Why gcc builds it: recorded, so that what tcc cannot take is visible in the results.
  if (o.compiler != build::Compiler::gcc) j["compile"]["not_tcc"] = tcc_said;
  return run_with_gcc(std::move(j), st, v, o, *runner, staging_ms, t0);
}

}  // namespace glgrade::run
