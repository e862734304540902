// Per-launch control groups: memory, process count and total CPU of the whole process tree.
//
// Each launch gets its own group (named glgrade-<hostpid>-<n>-<host's pid namespace>) nested
// under the host's own group in each hierarchy, so the limits compose with whatever limits the
// host itself runs under.
// cgroup v2 where /sys/fs/cgroup is the unified hierarchy with the memory and pids controllers
// delegated; cgroup v1 memory + pids (+ cpuacct, + cpu for the step's weight) otherwise; none at
// all when neither is writable, in which case the caller falls back to rlimits and says so
// ("rlimit").
//
// The weight matters beyond fairness: bwrap's --new-session puts every box in an autogroup of
// its own, which the scheduler weighs like the whole service, so three running boxes left the
// service's HTTP threads a quarter of the CPU (status polls p99 43 ms against 4 ms with no
// grading). A task in a cgroup other than the root is out of autogroup and weighs its group's
// weight.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sandbox/sandbox.h"

namespace glgrade::sandbox {

class Cgroup {
 public:
  // nullptr when no usable hierarchy; *why_not then says what is missing.
  static std::unique_ptr<Cgroup> create(const Limits& limits, std::string* why_not);
  ~Cgroup();  // kills what is left, removes the groups

  const char* kind() const { return v2_ ? "cgroup2" : "cgroup1"; }
  // Descriptors of the cgroup.procs files, opened before fork: the child writes "0" to each to
  // enter the groups while still root (async-signal-safe).
  const std::vector<int>& procs_fds() const { return procs_fds_; }

  double cpu_seconds() const;  // total of every task ever in the group; -1 if unknown
  uint64_t peak_memory() const;
  // Starts peak_memory() again from the present usage (a served box, between its steps): v1's
  // memory.max_usage_in_bytes takes it; v2's memory.peak only for reads of the same descriptor,
  // so false there.
  bool reset_peak_memory();
  long oom_kills() const;
  int peak_tasks() const;
  bool empty() const;
  void kill_all();  // SIGKILL every task until the group is empty (bounded)

 private:
  Cgroup() = default;
  bool v2_ = false;
  std::string memory_, pids_, cpu_;  // directories (all the same for v2)
  std::string weight_;  // v1 only: the group in a cpu hierarchy mounted apart from cpuacct
  std::vector<int> procs_fds_;
};

// Reads a small pseudo-file; empty on error.
std::string read_small_file(const std::string& path);

}  // namespace glgrade::sandbox
