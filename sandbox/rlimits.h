// Resource limits applied to the step's first process (inherited by everything it starts).
//
// The plan is computed before fork() so that the child only makes system calls: a multithreaded
// host may not allocate between fork() and exec().
#pragma once

#include <sys/resource.h>

#include "sandbox/sandbox.h"

namespace glgrade::sandbox {

struct RlimitPlan {
  struct Entry {
    int resource;
    rlimit value;
  };
  Entry entries[12];
  int count = 0;
};

// address_space: also set RLIMIT_AS to the memory limit (only when no cgroup bounds memory:
// llvmpipe reserves far more address space than it uses, see docs/sandbox.md).
// nproc: set RLIMIT_NPROC (meaningful only for a non-root UID; the kernel exempts root).
RlimitPlan plan_rlimits(const Limits& limits, bool address_space, bool nproc);

// Async-signal-safe. Returns 0 or the errno of the first failing setrlimit.
int apply_rlimits(const RlimitPlan& plan);

}  // namespace glgrade::sandbox
