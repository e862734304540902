// Runners started ahead of time. A warm runner has paid what does not depend on the program,
// in its own box: process start-up, libLLVM's relocation (~60 ms of page faults on this kind of
// VM), the OSMesa context and tcc's first compile. A run that takes one pays only for
// compiling and running the program. For processes that grade more than once: the service's
// workers, and `glgrade pool` behind the command line.
//
// A served pool (Serving::served) keeps served boxes instead (sandbox/served.h): a runner that
// forks a child per run, given back after each run and used again, up to kMaxServed runs. A run
// then pays for neither the box nor the process, only for its own context and program. It keeps
// a served box of glgrade-vrml beside them, for lab 1's scenes.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "run.h"
#include "sandbox/sandbox.h"
#include "sandbox/served.h"

namespace glgrade::run {

struct WarmRunner {
  std::string work;  // host work folder, /box to the runner; empty once a Staged owns it
  std::unique_ptr<sandbox::Process> proc;      // a runner for one program, or
  std::unique_ptr<sandbox::ServedBox> served;  // a served box (its folder stays its own)
  sandbox::Policy policy;  // the slot it runs in
  bool vrml = false;       // a served box of glgrade-vrml (lab 1's scenes), not of the runner
  WarmRunner() = default;
  WarmRunner(const WarmRunner&) = delete;
  WarmRunner& operator=(const WarmRunner&) = delete;
  ~WarmRunner();  // kills it if it still waits; removes the work folder unless owned elsewhere
};

enum class Serving { one_program, served };

class RunnerPool {
 public:
  // `policy.slot` is the first of the slots the pool's runners rotate through.
  // `shaders`: the shader cache of every runner it starts (never write: see sandbox::ShaderCache).
  // Serving::served only for a sandboxed policy (an unsandboxed pool keeps one-program runners).
  RunnerPool(Install install, sandbox::Policy policy, sandbox::Limits limits, size_t size,
             sandbox::ShaderCache shaders = {}, Serving serving = Serving::one_program);
  RunnerPool(const RunnerPool&) = delete;
  RunnerPool& operator=(const RunnerPool&) = delete;

  ~RunnerPool();

  // A waiting runner, or null when none is ready (the run then starts its own).
  std::unique_ptr<WarmRunner> take();
  // The served box of glgrade-vrml, or null (none ready, or not a served pool). A pool starts
  // one only after the first scene asked for it: most workers' grades have none.
  std::unique_ptr<WarmRunner> take_vrml();
  // A served box after its run, its folder emptied: kept for the next run while it can serve.
  void give_back(std::unique_ptr<WarmRunner> w);
  // Starts runners until `size` wait, from the calling thread, which must outlive them: a box
  // dies with the thread that started it (bwrap --die-with-parent is the thread's
  // PR_SET_PDEATHSIG).
  void refill();
  // The same from the pool's own thread, returning at once: for short-lived callers, after
  // they have replied (off the run's critical path).
  void refill_async();
  size_t waiting();
  const sandbox::Policy& policy() const { return policy_; }
  const sandbox::ShaderCache& shader_cache() const { return shaders_; }

  static constexpr int kSlots = 8;  // slots a pool rotates through (a run holds one)
  // Runs a served box answers before it is replaced: its server's own CPU (RLIMIT_CPU counts
  // it, as the step's limit) and whatever a run could leave that the server does not clear.
  static constexpr int kMaxServed = 100;

 private:
  std::unique_ptr<WarmRunner> start_one(bool vrml);
  static std::unique_ptr<WarmRunner> first_usable(std::deque<std::unique_ptr<WarmRunner>>& q);

  const Install install_;
  const sandbox::Policy policy_;
  const sandbox::Limits limits_;
  const sandbox::ShaderCache shaders_;
  const size_t size_;
  const Serving serving_;
  std::mutex mu_;
  std::deque<std::unique_ptr<WarmRunner>> ready_, ready_vrml_;
  int next_slot_ = 0;
  std::condition_variable wake_;
  bool refill_wanted_ = false, closing_ = false, vrml_wanted_ = false;
  std::thread filler_;  // started by the first refill_async()
};

}  // namespace glgrade::run
