#include "sandbox/chain.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <future>
#include <string>

#include "sandbox/access.h"
#include "sandbox/launch.h"
#include "sandbox/mounts.h"
#include "sandbox/namespaces.h"
#include "sandbox/privilege.h"
#include "sandbox/seccomp.h"
#include "sandbox/shader_cache.h"

namespace glgrade::sandbox {

uid_t slot_uid(int slot) {
  return kSlotUidBase + static_cast<uid_t>(slot);
}

std::vector<std::string> box_environment(const std::vector<std::string>& env,
                                         const ShaderCache& shader_cache) {
  std::vector<std::string> out;
  auto has = [&](const char* key) {
    std::string k = std::string(key) + "=";
    return std::any_of(out.begin(), out.end(),
                       [&](const std::string& e) { return e.rfind(k, 0) == 0; });
  };
  for (const std::string& e : env) {
    if (e.rfind("MESA_SHADER_CACHE_", 0) == 0 || e.rfind("MESA_DISK_CACHE_", 0) == 0 ||
        e.rfind("MESA_GLSL_CACHE_", 0) == 0)
      continue;
    out.push_back(e);
  }
  // Left to Mesa, a shader cache would be written to HOME: only the one the Spec names.
  for (std::string& e : shader_cache_environment(shader_cache)) out.push_back(std::move(e));
  if (!has("HOME")) out.emplace_back(std::string("HOME=") + kBoxHome);
  if (!has("TMPDIR")) out.emplace_back(std::string("TMPDIR=") + kBoxTmp);
  if (!has("PATH")) out.emplace_back("PATH=/usr/bin:/bin");
  // llvmpipe starts 2N+2 threads for N render threads; Limits::processes leaves room for N = 2.
  if (!has("LP_NUM_THREADS")) out.emplace_back("LP_NUM_THREADS=2");
  // glibc reserves 64 MiB of address space per arena and thread: few arenas keep llvmpipe's
  // threads within an address-space limit (see docs/sandbox.md).
  if (!has("MALLOC_ARENA_MAX")) out.emplace_back("MALLOC_ARENA_MAX=2");
  return out;
}

std::string bwrap_command(const Spec& spec, int seccomp_fd, std::vector<std::string>* a) {
  a->clear();
  a->emplace_back(kBwrap);
  append_namespace_args(a);
  if (std::string err = append_mount_args(spec, a); !err.empty()) return err;
  if (!valid_box_path(spec.cwd)) return "invalid working directory: " + spec.cwd;
  a->insert(a->end(), {"--chdir", spec.cwd, "--seccomp", std::to_string(seccomp_fd), "--"});
  if (spec.argv.empty()) return "empty argv";
  a->insert(a->end(), spec.argv.begin(), spec.argv.end());
  return {};
}

Prepared prepare_unsafe(const Spec& spec) {
  Prepared p;
  p.sandboxed = false;
  if (spec.argv.empty() || spec.argv[0].empty() || spec.argv[0][0] != '/') {
    p.setup_error = "argv[0] must be an absolute path";
    return p;
  }
  p.exec_path = spec.argv[0];
  p.chdir = spec.cwd;
  p.argv = spec.argv;
  p.env = spec.env;
  p.memory_accounting = "rlimit";
  // Root is exempt from RLIMIT_NPROC anyway; for a student's own account it is their budget.
  p.rlimits = plan_rlimits(spec.limits, /*address_space=*/true, /*nproc=*/::geteuid() != 0);
  return p;
}

Prepared prepare_sandboxed(const Spec& spec, const Policy& policy) {
  Prepared p;
  p.sandboxed = true;
  start_availability_probe();
  if (!can_switch_uid()) {
    p.setup_error = "sandbox unavailable: " + check_available();
    return p;
  }
  if (policy.slot < 0 || policy.slot >= kMaxSlots) {
    p.setup_error = "slot out of range: " + std::to_string(policy.slot);
    return p;
  }
  int seccomp_target = 2;
  for (const Channel& c : spec.outputs) seccomp_target = std::max(seccomp_target, c.child_fd);
  ++seccomp_target;
  if (std::string err = bwrap_command(spec, seccomp_target, &p.argv); !err.empty()) {
    p.setup_error = err;
    return p;
  }
  std::string err;
  int fd = seccomp_program_fd(&err);
  if (fd < 0) {
    p.setup_error = err;
    return p;
  }
  p.extra_fds.emplace_back(fd, seccomp_target);
  p.exec_path = kBwrap;
  p.env = box_environment(spec.env, spec.shader_cache);
  p.switch_uid = true;
  p.uid = spec.shader_cache.mode == ShaderCache::Mode::write ? kShaderWriterUid
                                                             : slot_uid(policy.slot);
  p.gid = static_cast<gid_t>(p.uid);
  // bwrap resolves the binds as that UID: a closed folder lets it, and only it, in.
  for (const Bind& b : spec.binds) {
    struct stat st {};
    if (!b.private_folder || (::stat(b.host_path.c_str(), &st) == 0 && (st.st_mode & S_IXOTH)))
      continue;
    if (std::string why = open_to_uid(b.host_path, p.uid, b.writable); !why.empty()) {
      p.setup_error = why;
      return p;
    }
  }
  std::string why_no_cgroup;
  p.cgroup = Cgroup::create(spec.limits, &why_no_cgroup);
  p.memory_accounting = p.cgroup ? p.cgroup->kind() : "rlimit";
  // With a cgroup, its pids.max bounds this launch's tasks alone. RLIMIT_NPROC counts every task
  // of the slot's UID, so it would make concurrent launches in a slot (a run's runner beside its
  // compile, two runs of one grader) take each other's budget: a box that cannot fork its init
  // then fails as the program's fault, depending on the load. It stays for the rlimit fallback.
  p.rlimits = plan_rlimits(spec.limits, /*address_space=*/!p.cgroup, /*nproc=*/!p.cgroup);
  return p;
}

namespace {

// The namespace probe starts a throw-away box (~30 ms, most of it creating the network
// namespace): it runs beside the first real step instead of before it. Nothing depends on it
// for safety (a box that cannot be made runs nothing); it only tells a grader fault from the
// program's, which every sandboxed wait() checks (launcher.cpp).
std::shared_future<std::string>& probe() {
  static std::shared_future<std::string> f =
      std::async(std::launch::async, []() -> std::string {
        if (std::string why = why_cannot_switch_uid(); !why.empty()) return why;
        std::string err;
        if (seccomp_program(&err).empty()) return "cannot build the seccomp filter: " + err;
        return probe_namespaces(slot_uid(0), static_cast<gid_t>(slot_uid(0)));
      }).share();
  return f;
}

}  // namespace

void start_availability_probe() {
  probe();
}

std::string check_available() {
  return probe().get();
}

std::unique_ptr<Process> start(const Spec& spec, const Policy& policy) {
  Prepared p = policy.isolation == Isolation::unsafe_none ? prepare_unsafe(spec)
                                                          : prepare_sandboxed(spec, policy);
  return launch(spec, std::move(p));
}

Result run(const Spec& spec, const Policy& policy) {
  return start(spec, policy)->wait();
}

}  // namespace glgrade::sandbox
