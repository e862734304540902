#include "sandbox/rlimits.h"

#include <cerrno>
#include <cmath>

namespace glgrade::sandbox {
namespace {
void add(RlimitPlan& p, int resource, rlim_t soft, rlim_t hard) {
  p.entries[p.count++] = {resource, {soft, hard}};
}
}  // namespace

RlimitPlan plan_rlimits(const Limits& limits, bool address_space, bool nproc) {
  RlimitPlan p;
  // SIGXCPU at the soft limit, SIGKILL one second later if the program catches SIGXCPU.
  rlim_t cpu = static_cast<rlim_t>(std::ceil(limits.cpu_seconds > 0 ? limits.cpu_seconds : 1));
  add(p, RLIMIT_CPU, cpu, cpu + 1);
  add(p, RLIMIT_FSIZE, limits.file_bytes, limits.file_bytes);
  add(p, RLIMIT_NOFILE, static_cast<rlim_t>(limits.open_files),
      static_cast<rlim_t>(limits.open_files));
  add(p, RLIMIT_CORE, 0, 0);
  add(p, RLIMIT_STACK, limits.stack_bytes, limits.stack_bytes);
  add(p, RLIMIT_MEMLOCK, 1 << 20, 1 << 20);
  add(p, RLIMIT_MSGQUEUE, 0, 0);
  add(p, RLIMIT_RTPRIO, 0, 0);
  if (address_space) add(p, RLIMIT_AS, limits.memory_bytes, limits.memory_bytes);
  if (nproc) {
    add(p, RLIMIT_NPROC, static_cast<rlim_t>(limits.processes),
        static_cast<rlim_t>(limits.processes));
  }
  return p;
}

int apply_rlimits(const RlimitPlan& plan) {
  for (int i = 0; i < plan.count; ++i) {
    if (setrlimit(plan.entries[i].resource, &plan.entries[i].value) != 0) return errno;
  }
  return 0;
}

}  // namespace glgrade::sandbox
