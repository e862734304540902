#include "sandbox/seccomp.h"

#include <fcntl.h>
#include <sched.h>
#include <seccomp.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>

namespace glgrade::sandbox {
namespace {

// Calls denied outright, whatever their arguments.
const char* const kDenied[] = {
    // inspecting or steering other processes
    "ptrace", "process_vm_readv", "process_vm_writev", "pidfd_getfd", "kcmp",
    // the mount family and namespaces
    "mount", "umount2", "pivot_root", "chroot", "move_mount", "open_tree", "fsopen", "fsconfig",
    "fsmount", "fspick", "mount_setattr", "unshare", "setns",
    // kernel attack surface a lab never needs
    "bpf", "perf_event_open", "io_uring_setup", "io_uring_enter", "io_uring_register", "keyctl",
    "add_key", "request_key", "userfaultfd", "init_module", "finit_module", "delete_module",
    "kexec_load", "kexec_file_load", "open_by_handle_at", "name_to_handle_at", "lookup_dcookie",
    "fanotify_init", "quotactl", "quotactl_fd", "acct", "swapon", "swapoff", "reboot", "syslog",
    "vhangup", "iopl", "ioperm", "settimeofday", "clock_settime", "clock_adjtime", "adjtimex",
    "sethostname", "setdomainname", "uselib", "nfsservctl",
};

constexpr unsigned long kNamespaceFlags[] = {CLONE_NEWNS,  CLONE_NEWUSER, CLONE_NEWPID,
                                             CLONE_NEWNET, CLONE_NEWUTS,  CLONE_NEWIPC,
                                             CLONE_NEWCGROUP, CLONE_NEWTIME};

std::string build(std::vector<unsigned char>* out) {
  scmp_filter_ctx ctx = seccomp_init(SCMP_ACT_ALLOW);
  if (!ctx) return "seccomp_init failed";
  struct Guard {
    scmp_filter_ctx c;
    ~Guard() { seccomp_release(c); }
  } guard{ctx};
  const uint32_t kill = SCMP_ACT_KILL_PROCESS;
  int rc = seccomp_attr_set(ctx, SCMP_FLTATR_ACT_BADARCH, kill);
  // bwrap sets NO_NEW_PRIVS itself; the host sets it too before exec.
  if (rc == 0) rc = seccomp_attr_set(ctx, SCMP_FLTATR_CTL_NNP, 0);
  if (rc != 0) return std::string("seccomp_attr_set: ") + std::strerror(-rc);
  auto add = [&](uint32_t action, const char* name, unsigned n, const scmp_arg_cmp* args) {
    int nr = seccomp_syscall_resolve_name(name);
    if (nr == __NR_SCMP_ERROR) return std::string();  // unknown on this architecture
    int r = seccomp_rule_add_array(ctx, action, nr, n, args);
    return r == 0 ? std::string() : std::string("seccomp rule for ") + name + ": " +
                                        std::strerror(-r);
  };
  std::string err;
  for (const char* name : kDenied) {
    if (!(err = add(kill, name, 0, nullptr)).empty()) return err;
  }
  // Only AF_UNIX sockets (Mesa and glibc may use them locally; there is no network anyway).
  for (const char* name : {"socket", "socketpair"}) {
    scmp_arg_cmp not_unix = SCMP_A0(SCMP_CMP_NE, AF_UNIX);
    if (!(err = add(kill, name, 1, &not_unix)).empty()) return err;
  }
  // Faking terminal input to the grader's session (the box also has its own session).
  for (unsigned long req : {static_cast<unsigned long>(TIOCSTI),
                            static_cast<unsigned long>(TIOCLINUX)}) {
    scmp_arg_cmp cmd = SCMP_A1(SCMP_CMP_MASKED_EQ, 0xffffffffu, req);
    if (!(err = add(kill, "ioctl", 1, &cmd)).empty()) return err;
  }
  for (unsigned long flag : kNamespaceFlags) {
    scmp_arg_cmp has = SCMP_A0(SCMP_CMP_MASKED_EQ, flag, flag);
    if (!(err = add(kill, "clone", 1, &has)).empty()) return err;
  }
  if (!(err = add(SCMP_ACT_ERRNO(ENOSYS), "clone3", 0, nullptr)).empty()) return err;
  // Objects of the box's IPC namespace outlive the processes that made them: in a served box
  // (served.h) one step's would wait for the next. No lab uses them; refused as absent.
  for (const char* name : {"shmget", "semget", "msgget", "mq_open"})
    if (!(err = add(SCMP_ACT_ERRNO(ENOSYS), name, 0, nullptr)).empty()) return err;

  int fd = memfd_create("glgrade-seccomp", MFD_CLOEXEC);
  if (fd < 0) return std::string("memfd_create: ") + std::strerror(errno);
  rc = seccomp_export_bpf(ctx, fd);
  if (rc != 0) {
    ::close(fd);
    return std::string("seccomp_export_bpf: ") + std::strerror(-rc);
  }
  off_t size = ::lseek(fd, 0, SEEK_END);
  out->resize(static_cast<size_t>(size));
  ssize_t got = ::pread(fd, out->data(), out->size(), 0);
  ::close(fd);
  if (got != size) return "cannot read back the exported seccomp program";
  return {};
}

}  // namespace

const std::vector<unsigned char>& seccomp_program(std::string* error) {
  static std::once_flag once;
  static std::vector<unsigned char> program;
  static std::string build_error;
  std::call_once(once, [] { build_error = build(&program); });
  if (!build_error.empty()) {
    *error = build_error;
    static const std::vector<unsigned char> none;
    return none;
  }
  return program;
}

int seccomp_program_fd(std::string* error) {
  const auto& prog = seccomp_program(error);
  if (prog.empty()) return -1;
  int fd = memfd_create("glgrade-seccomp", MFD_CLOEXEC | MFD_ALLOW_SEALING);
  if (fd < 0) {
    *error = std::string("memfd_create: ") + std::strerror(errno);
    return -1;
  }
  if (::write(fd, prog.data(), prog.size()) != static_cast<ssize_t>(prog.size()) ||
      ::lseek(fd, 0, SEEK_SET) != 0) {
    *error = "cannot write the seccomp program";
    ::close(fd);
    return -1;
  }
  fcntl(fd, F_ADD_SEALS, F_SEAL_WRITE | F_SEAL_GROW | F_SEAL_SHRINK | F_SEAL_SEAL);
  return fd;
}

std::vector<std::string> seccomp_denied_calls() {
  std::vector<std::string> out(std::begin(kDenied), std::end(kDenied));
  out.insert(out.end(), {"socket (except AF_UNIX)", "socketpair (except AF_UNIX)",
                         "ioctl TIOCSTI/TIOCLINUX", "clone with CLONE_NEW* flags",
                         "clone3 (ENOSYS, glibc falls back to clone)",
                         "shmget, semget, msgget, mq_open (ENOSYS)"});
  return out;
}

}  // namespace glgrade::sandbox
