// Turning what was observed about a finished step into a Verdict.
//
// Pure function of the observation, so every rule is unit-tested without launching anything.
// Nothing the program writes (its output, its files) can produce internal_error: only facts the
// host itself established (a launch that failed, a sandbox that did not come up).
#pragma once

#include <string>

#include "sandbox/sandbox.h"

namespace glgrade::sandbox {

enum class HostKill { none, wall_time, cpu_time, output_cap };

struct Observation {
  std::string setup_error;  // non-empty: the sandbox could not start the step
  bool exited = false;      // normal exit (otherwise killed by signal, see signal)
  int exit_code = -1;
  int signal = 0;
  // Under bubblewrap the step's status arrives as bwrap's exit code, 128+N for death by signal N;
  // when true such codes are read as signals (a program calling exit(128+N) only fools itself).
  bool exit_code_encodes_signal = false;
  HostKill host_kill = HostKill::none;
  int truncated_channel = -1;  // child fd of an overflowing channel, -1 if none
  long oom_kills = 0;          // from the memory cgroup
  bool memory_rlimit_only = false;
  double cpu_seconds = 0, wall_seconds = 0;
  uint64_t peak_memory_bytes = 0;
  Limits limits;
};

struct Classified {
  Verdict verdict;
  int exit_code;
  int signal;
  std::string detail;
};

Classified classify(const Observation& o);

// "SIGSEGV", "SIGKILL", ... ("signal 77" for unknown numbers).
std::string signal_name(int sig);

}  // namespace glgrade::sandbox
