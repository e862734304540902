#include "sandbox/verdict.h"

#include <csignal>
#include <cstdio>
#include <cstring>

namespace glgrade::sandbox {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::ok: return "ok";
    case Verdict::runtime_error: return "runtime_error";
    case Verdict::time_limit: return "time_limit";
    case Verdict::memory_limit: return "memory_limit";
    case Verdict::output_limit: return "output_limit";
    case Verdict::security_violation: return "security_violation";
    case Verdict::internal_error: return "internal_error";
  }
  return "internal_error";
}

std::string signal_name(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  if (abbrev) return std::string("SIG") + abbrev;
  return "signal " + std::to_string(sig);
}

namespace {
std::string fmt(const char* f, double a, double b) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}
}  // namespace

Classified classify(const Observation& o) {
  if (!o.setup_error.empty()) return {Verdict::internal_error, -1, 0, o.setup_error};

  int code = o.exited ? o.exit_code : -1;
  int sig = o.exited ? 0 : o.signal;
  if (o.exited && o.exit_code_encodes_signal && code > 128 && code < 128 + 65) {
    sig = code - 128;
    code = -1;
  }

  switch (o.host_kill) {
    case HostKill::wall_time:
      return {Verdict::time_limit, code, sig,
              fmt("wall time %.1f s exceeded (limit %.1f s)", o.wall_seconds,
                  o.limits.wall_seconds)};
    case HostKill::cpu_time:
      return {Verdict::time_limit, code, sig,
              fmt("CPU time %.1f s exceeded (limit %.1f s)", o.cpu_seconds, o.limits.cpu_seconds)};
    case HostKill::output_cap:
      return {Verdict::output_limit, code, sig,
              "output on descriptor " + std::to_string(o.truncated_channel) +
                  " exceeded its cap (truncated)"};
    case HostKill::none: break;
  }
  if (o.oom_kills > 0) {
    return {Verdict::memory_limit, code, sig,
            "memory limit of " + std::to_string(o.limits.memory_bytes >> 20) +
                " MiB reached (killed by the cgroup OOM killer)"};
  }
  if (sig == SIGSYS) {
    return {Verdict::security_violation, code, sig,
            "a denied system call was attempted (killed by the seccomp filter)"};
  }
  if (sig == SIGXCPU || (sig == SIGKILL && o.cpu_seconds >= o.limits.cpu_seconds)) {
    return {Verdict::time_limit, code, sig,
            fmt("CPU time %.1f s exceeded (limit %.1f s)", o.cpu_seconds, o.limits.cpu_seconds)};
  }
  if (sig == SIGXFSZ) {
    return {Verdict::output_limit, code, sig,
            "file size limit of " + std::to_string(o.limits.file_bytes >> 20) + " MiB reached"};
  }
  // Without a memory cgroup an exhausted RLIMIT_AS shows up as whatever the program does when
  // allocation fails; a crash at a peak close to the limit is attributed to the limit.
  if (o.memory_rlimit_only && sig != 0 &&
      o.peak_memory_bytes >= o.limits.memory_bytes / 10 * 9) {
    return {Verdict::memory_limit, code, sig,
            "memory limit of " + std::to_string(o.limits.memory_bytes >> 20) +
                " MiB reached (address-space limit, " + signal_name(sig) + ")"};
  }
  if (sig != 0) return {Verdict::runtime_error, code, sig, "killed by " + signal_name(sig)};
  if (code != 0) {
    return {Verdict::runtime_error, code, 0, "exited with code " + std::to_string(code)};
  }
  if (o.truncated_channel >= 0) {
    return {Verdict::output_limit, code, 0,
            "output on descriptor " + std::to_string(o.truncated_channel) + " was truncated"};
  }
  return {Verdict::ok, 0, 0, ""};
}

}  // namespace glgrade::sandbox
