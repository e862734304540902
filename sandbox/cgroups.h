// Per-launch control groups: memory, process count and total CPU of the whole process tree.
//
// Each launch gets its own group (named glgrade-<hostpid>-<n>) nested under the host's own group
// in each hierarchy, so the limits compose with whatever limits the host itself runs under.
// cgroup v2 where /sys/fs/cgroup is the unified hierarchy with the memory and pids controllers
// delegated; cgroup v1 memory + pids (+ cpuacct) otherwise; none at all when neither is writable,
// in which case the caller falls back to rlimits and says so ("rlimit").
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
  long oom_kills() const;
  int peak_tasks() const;
  bool empty() const;
  void kill_all();  // SIGKILL every task until the group is empty (bounded)

 private:
  Cgroup() = default;
  bool v2_ = false;
  std::string memory_, pids_, cpu_;  // directories (all the same for v2)
  std::vector<int> procs_fds_;
};

// Reads a small pseudo-file; empty on error.
std::string read_small_file(const std::string& path);

}  // namespace glgrade::sandbox
