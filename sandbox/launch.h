// Internal: what the launch chain hands to the launcher (fork, descriptors, wait, accounting).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sandbox/cgroups.h"
#include "sandbox/rlimits.h"
#include "sandbox/sandbox.h"
#include "sandbox/verdict.h"

namespace glgrade::sandbox {

struct Prepared {
  std::string setup_error;  // non-empty: do not launch, report internal_error
  std::string exec_path;
  std::string chdir;  // unsandboxed runs: the child's working directory (bwrap has --chdir)
  std::vector<std::string> argv, env;
  // Host descriptors to place at fixed numbers in the child (seccomp program, bwrap status).
  // The launcher owns and closes them.
  std::vector<std::pair<int, int>> extra_fds;
  bool switch_uid = false;
  uid_t uid = 0;
  gid_t gid = 0;
  bool sandboxed = false;
  std::unique_ptr<Cgroup> cgroup;
  std::string memory_accounting;  // "cgroup2", "cgroup1", "rlimit"
  RlimitPlan rlimits;
};

// A step spawned with its descriptors: the launcher's Process and the served box (served.cpp)
// are both built on it. The holder closes the descriptors.
struct Started {
  pid_t pid = -1;
  int pidfd = -1;
  bool reaped = false;  // the launch failed and the child was reaped (prep.setup_error says why)
  int stdin_fd = -1;    // the write end of fd 0 when Spec::stdin_pipe
  std::vector<int> out_fds;  // read ends, non-blocking, in the order of Spec::outputs
  std::chrono::steady_clock::time_point start;
};

// Appends what a channel gave under its cap; true when this is the first byte past it (the
// channel is then marked truncated).
bool append_capped(Output& out, const char* data, size_t n, size_t cap);
// The result's verdict and accounting from what was observed (verdict.h's classify).
void fill_result(const Observation& o, Result& r);

// Spawns the prepared step; on failure prep.setup_error says why. The extra_fds stay open.
Started spawn_step(const Spec& spec, Prepared& prep);
// SIGKILL to the step's process group, the step and every task of its cgroup.
void kill_step(const Started& st, Cgroup* cgroup);

Prepared prepare_unsafe(const Spec& spec);
Prepared prepare_sandboxed(const Spec& spec, const Policy& policy);

std::unique_ptr<Process> launch(const Spec& spec, Prepared prepared);

}  // namespace glgrade::sandbox
