// Spawn and exec of one step, its output pipes, the wall clock and the accounting.
#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>
#include <grp.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "sandbox/launch.h"
#include "sandbox/privilege.h"
#include "sandbox/verdict.h"

namespace glgrade::sandbox {
namespace {

using Clock = std::chrono::steady_clock;

int pidfd_open(pid_t pid) { return static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)); }

// Everything the child touches after fork, laid out before fork.
struct ChildArgs {
  const char* path;
  char* const* argv;
  char* const* envp;
  std::vector<int> src, dst;  // descriptor moves
  const std::vector<int>* cgroup_fds;
  const RlimitPlan* rlimits;
  bool switch_uid;
  uid_t uid;
  gid_t gid;
  pid_t parent;
  int error_fd;
  const char* chdir;  // nullptr: stay
};

[[noreturn]] void child_fail(int error_fd, int stage, int err) {
  int msg[2] = {stage, err};
  (void)!::write(error_fd, msg, sizeof msg);
  _exit(127);
}

// Async-signal-safe only, and writing no memory but its own stack: it runs in the host's
// memory (spawn(), below) while the thread that made it waits.
[[noreturn]] void child_main(const ChildArgs& a) {
  int err_fd = a.error_fd;
  ::setpgid(0, 0);
  for (int fd : *a.cgroup_fds) {
    if (::write(fd, "0", 1) != 1) child_fail(err_fd, 1, errno);
  }
  int high = 3;
  for (int d : a.dst) high = std::max(high, d + 1);
  for (int s : a.src) high = std::max(high, s + 1);
  high = std::max(high, err_fd + 1);
  int tmp[64];
  size_t n = a.src.size();
  for (size_t i = 0; i < n; ++i) {
    tmp[i] = ::fcntl(a.src[i], F_DUPFD_CLOEXEC, high);
    if (tmp[i] < 0) child_fail(err_fd, 2, errno);
  }
  int err_tmp = ::fcntl(err_fd, F_DUPFD_CLOEXEC, high);
  if (err_tmp < 0) child_fail(err_fd, 2, errno);
  err_fd = err_tmp;
  int max_dst = 2;
  for (size_t i = 0; i < n; ++i) {
    if (::dup2(tmp[i], a.dst[i]) < 0) child_fail(err_fd, 3, errno);
    max_dst = std::max(max_dst, a.dst[i]);
  }
  if (::dup3(err_fd, max_dst + 1, O_CLOEXEC) < 0) child_fail(err_fd, 3, errno);
  err_fd = max_dst + 1;
  ::syscall(SYS_close_range, max_dst + 2, ~0u, 0);

  // Every signal arrives blocked (spawn()): the host's handlers, which would run here on the
  // host's memory, are replaced before any signal can be taken.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  for (int s = 1; s < NSIG; ++s) ::sigaction(s, &dfl, nullptr);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);

  if (int e = apply_rlimits(*a.rlimits)) child_fail(err_fd, 4, e);
  if (a.switch_uid) {
    // The system calls themselves: glibc's wrappers would ask every thread of the host to
    // change too (its list of them is in the memory this child shares), and wait for them.
    if (::syscall(SYS_setgroups, 0, nullptr) != 0) child_fail(err_fd, 5, errno);
    if (::syscall(SYS_setresgid, a.gid, a.gid, a.gid) != 0) child_fail(err_fd, 5, errno);
    if (::syscall(SYS_setresuid, a.uid, a.uid, a.uid) != 0) child_fail(err_fd, 5, errno);
    if (int e = drop_all_capabilities()) child_fail(err_fd, 5, e);
  }
  if (::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) child_fail(err_fd, 6, errno);
  // After the UID change, which clears it; the host dying takes the step with it.
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) child_fail(err_fd, 6, errno);
  if (::getppid() != a.parent) _exit(127);
  if (a.chdir && ::chdir(a.chdir) != 0) child_fail(err_fd, 8, errno);
  ::execve(a.path, a.argv, a.envp);
  child_fail(err_fd, 7, errno);
}

int child_entry(void* args) { child_main(*static_cast<const ChildArgs*>(args)); }

// The child as posix_spawn makes it: in the host's memory (CLONE_VM) on a stack of its own, the
// calling thread stopped until it has exec'd or failed (CLONE_VFORK). fork() of the service, a
// process of ~150 MiB and 70 threads, copied its page tables for every step and then made each
// thread's next write to any page a copy-on-write fault: a status poll after a launch spent
// 10-30 ms of CPU in them on this VM. Returns the pid, or -1 with errno.
pid_t spawn(const ChildArgs& a) {
  constexpr size_t kStack = 256 << 10;
  void* stack = ::mmap(nullptr, kStack, PROT_READ | PROT_WRITE,
                       MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
  if (stack == MAP_FAILED) return -1;
  sigset_t all, old;
  sigfillset(&all);
  ::pthread_sigmask(SIG_SETMASK, &all, &old);
  const pid_t pid = ::clone(child_entry, static_cast<char*>(stack) + kStack,
                            CLONE_VM | CLONE_VFORK | SIGCHLD, const_cast<ChildArgs*>(&a));
  const int err = errno;
  ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
  ::munmap(stack, kStack);  // the child no longer runs on it: it has exec'd or exited
  errno = err;
  return pid;
}

const char* stage_name(int stage) {
  switch (stage) {
    case 1: return "entering the cgroup";
    case 2:
    case 3: return "setting up descriptors";
    case 4: return "setting rlimits";
    case 5: return "switching to the slot UID";
    case 6: return "prctl";
    case 7: return "exec";
    case 8: return "changing to the working directory";
  }
  return "launch";
}

std::vector<char*> c_strings(std::vector<std::string>& v) {
  std::vector<char*> out;
  for (auto& s : v) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

}  // namespace

Started spawn_step(const Spec& spec, Prepared& prep) {
  Started st;
  std::vector<int> src, dst;
  std::vector<int> child_ends;
  auto fail = [&](const std::string& what) {
    prep.setup_error = what + ": " + std::strerror(errno);
    for (int fd : child_ends) ::close(fd);
  };
  if (spec.outputs.size() > 48) {
    prep.setup_error = "too many output channels";
    return st;
  }
  int in[2];
  if (spec.stdin_pipe) {
    if (::pipe2(in, O_CLOEXEC) != 0) return fail("pipe"), st;
    st.stdin_fd = in[1];
    child_ends.push_back(in[0]);
  } else {
    in[0] = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (in[0] < 0) return fail("/dev/null"), st;
    child_ends.push_back(in[0]);
  }
  src.push_back(in[0]);
  dst.push_back(0);
  for (const Channel& ch : spec.outputs) {
    int p[2];
    if (::pipe2(p, O_CLOEXEC | O_NONBLOCK) != 0) return fail("pipe"), st;
    // The child's end blocks: a program must not see EAGAIN on its stdout.
    ::fcntl(p[1], F_SETFL, 0);
    st.out_fds.push_back(p[0]);
    child_ends.push_back(p[1]);
    src.push_back(p[1]);
    dst.push_back(ch.child_fd);
  }
  for (auto& [fd, target] : prep.extra_fds) {
    src.push_back(fd);
    dst.push_back(target);
  }
  int err[2];
  if (::pipe2(err, O_CLOEXEC) != 0) return fail("pipe"), st;

  auto argv = c_strings(prep.argv);
  auto envp = c_strings(prep.env);
  static const std::vector<int> no_fds;
  ChildArgs a{prep.exec_path.c_str(),
              argv.data(),
              envp.data(),
              src,
              dst,
              prep.cgroup ? &prep.cgroup->procs_fds() : &no_fds,
              &prep.rlimits,
              prep.switch_uid,
              prep.uid,
              prep.gid,
              ::getpid(),
              err[1],
              prep.chdir.empty() ? nullptr : prep.chdir.c_str()};
  st.start = Clock::now();
  st.pid = spawn(a);
  ::close(err[1]);
  for (int fd : child_ends) ::close(fd);
  if (st.pid < 0) {
    ::close(err[0]);
    prep.setup_error = std::string("clone: ") + std::strerror(errno);
    return st;
  }
  st.pidfd = pidfd_open(st.pid);
  int msg[2];
  ssize_t got;
  do got = ::read(err[0], msg, sizeof msg);
  while (got < 0 && errno == EINTR);
  ::close(err[0]);
  if (got == sizeof msg) {
    prep.setup_error = std::string("launch failed while ") + stage_name(msg[0]) + ": " +
                       std::strerror(msg[1]);
    int status;
    ::waitpid(st.pid, &status, 0);
    st.reaped = true;
  }
  return st;
}

bool write_to_step(int fd, const std::string& s) {
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  size_t done = 0;
  while (done < s.size()) {
    ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
  if (done < s.size()) {
    timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);  // a pending SIGPIPE, if the write raised one
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return done == s.size();
}

bool append_capped(Output& out, const char* data, size_t n, size_t cap) {
  const size_t keep = std::min(n, cap - std::min(cap, out.data.size()));
  out.data.append(data, keep);
  if (keep == n || out.truncated) return false;
  out.truncated = true;
  return true;
}

void fill_result(const Observation& o, Result& r) {
  const Classified c = classify(o);
  r.verdict = c.verdict;
  r.exit_code = c.exit_code;
  r.signal = c.signal;
  r.detail = c.detail;
  r.cpu_seconds = o.cpu_seconds;
  r.wall_seconds = o.wall_seconds;
  r.peak_memory_bytes = o.peak_memory_bytes;
}

void kill_step(const Started& st, Cgroup* cgroup) {
  if (st.pid <= 0 || st.reaped) return;
  ::kill(-st.pid, SIGKILL);
  ::kill(st.pid, SIGKILL);
  if (cgroup) cgroup->kill_all();
}

namespace {

class ProcessImpl final : public Process {
 public:
  ProcessImpl(const Spec& spec, Prepared prep) : spec_(spec), prep_(std::move(prep)) {
    if (prep_.setup_error.empty()) st_ = spawn_step(spec_, prep_);
    for (auto& [fd, target] : prep_.extra_fds) ::close(fd);
  }
  ~ProcessImpl() override {
    if (st_.pid > 0 && !st_.reaped) {
      kill_tree();
      int status;
      ::waitpid(st_.pid, &status, 0);
    }
    for (int fd : st_.out_fds) if (fd >= 0) ::close(fd);
    if (st_.stdin_fd >= 0) ::close(st_.stdin_fd);
    if (st_.pidfd >= 0) ::close(st_.pidfd);
  }

  int stdin_fd() override { return st_.stdin_fd; }
  void close_stdin() override {
    if (st_.stdin_fd >= 0) ::close(st_.stdin_fd);
    st_.stdin_fd = -1;
  }
  void restart_wall_clock() override { st_.start = Clock::now(); }
  void lower_cpu_limit(double seconds) override {
    if (seconds > 0 && seconds < spec_.limits.cpu_seconds) spec_.limits.cpu_seconds = seconds;
  }

  Result wait() override {
    Observation o;
    o.limits = spec_.limits;
    o.exit_code_encodes_signal = prep_.sandboxed;
    o.memory_rlimit_only = prep_.memory_accounting == "rlimit";
    Result r;
    r.memory_accounting = prep_.memory_accounting;
    r.isolation = prep_.sandboxed ? "bubblewrap+seccomp" : "none (UNSAFE)";
    r.outputs.resize(spec_.outputs.size());
    o.setup_error = prep_.setup_error;
    if (o.setup_error.empty() && !waited_) collect(o, r);
    waited_ = true;
    // A box that could not be made failed before the program: that is the grader's fault.
    if (prep_.sandboxed && o.setup_error.empty())
      if (std::string why = check_available(); !why.empty())
        o.setup_error = "sandbox unavailable: " + why;
    fill_result(o, r);
    r.outputs = std::move(outputs_);
    r.outputs.resize(spec_.outputs.size());
    return r;
  }

 private:
  void kill_tree() { kill_step(st_, prep_.cgroup.get()); }

  // Reads what is available on channel i; false at EOF.
  bool drain(size_t i, Observation& o) {
    char buf[65536];
    for (;;) {
      ssize_t n = ::read(st_.out_fds[i], buf, sizeof buf);
      if (n > 0) {
        if (append_capped(outputs_[i], buf, static_cast<size_t>(n), spec_.outputs[i].cap_bytes)) {
          if (o.truncated_channel < 0) o.truncated_channel = spec_.outputs[i].child_fd;
          if (!st_.reaped && o.host_kill == HostKill::none) {
            o.host_kill = HostKill::output_cap;
            kill_tree();
          }
        }
        continue;
      }
      if (n == 0) return false;
      if (errno == EINTR) continue;
      return errno == EAGAIN || errno == EWOULDBLOCK;
    }
  }

  void collect(Observation& o, Result& r) {
    outputs_.resize(spec_.outputs.size());
    const auto deadline = st_.start + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(spec_.limits.wall_seconds));
    Clock::time_point drain_deadline{};
    rusage ru{};
    int status = 0;
    for (;;) {
      auto now = Clock::now();
      if (!st_.reaped && now >= deadline && o.host_kill == HostKill::none) {
        o.host_kill = HostKill::wall_time;
        kill_tree();
      }
      std::vector<pollfd> pfds;
      std::vector<size_t> which;
      for (size_t i = 0; i < st_.out_fds.size(); ++i) {
        if (st_.out_fds[i] < 0) continue;
        pfds.push_back({st_.out_fds[i], POLLIN, 0});
        which.push_back(i);
      }
      if (!st_.reaped) pfds.push_back({st_.pidfd, POLLIN, 0});
      if (st_.reaped && (pfds.empty() || now >= drain_deadline)) break;
      int timeout = 100;
      if (!st_.reaped) {
        auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count();
        timeout = static_cast<int>(std::clamp<long long>(left, 1, 100));
      }
      int n = ::poll(pfds.data(), pfds.size(), timeout);
      if (n < 0 && errno != EINTR) break;
      for (size_t k = 0; k < which.size(); ++k) {
        if (pfds[k].revents == 0) continue;
        if (!drain(which[k], o)) {
          ::close(st_.out_fds[which[k]]);
          st_.out_fds[which[k]] = -1;
        }
      }
      if (!st_.reaped && prep_.cgroup && o.host_kill == HostKill::none) {
        double cpu = prep_.cgroup->cpu_seconds();
        if (cpu > spec_.limits.cpu_seconds) {
          o.host_kill = HostKill::cpu_time;
          kill_tree();
        }
      }
      if (!st_.reaped) {
        pid_t w = ::wait4(st_.pid, &status, WNOHANG, &ru);
        if (w == st_.pid) {
          st_.reaped = true;
          o.wall_seconds = std::chrono::duration<double>(Clock::now() - st_.start).count();
          // Whatever is left of the tree (daemonised grandchildren) goes too; their pipes then
          // reach EOF, but a stuck writer must not hold the host forever.
          ::kill(-st_.pid, SIGKILL);
          if (prep_.cgroup) prep_.cgroup->kill_all();
          drain_deadline = Clock::now() + std::chrono::milliseconds(500);
        }
      }
    }
    if (!st_.reaped) {
      kill_tree();
      ::wait4(st_.pid, &status, 0, &ru);
      st_.reaped = true;
      o.wall_seconds = std::chrono::duration<double>(Clock::now() - st_.start).count();
    }
    o.exited = WIFEXITED(status);
    o.exit_code = o.exited ? WEXITSTATUS(status) : -1;
    o.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    double ru_cpu = ru.ru_utime.tv_sec + ru.ru_utime.tv_usec / 1e6 + ru.ru_stime.tv_sec +
                    ru.ru_stime.tv_usec / 1e6;
    o.cpu_seconds = ru_cpu;
    o.peak_memory_bytes = static_cast<uint64_t>(ru.ru_maxrss) * 1024;
    if (prep_.cgroup) {
      o.cpu_seconds = std::max(ru_cpu, prep_.cgroup->cpu_seconds());
      if (uint64_t peak = prep_.cgroup->peak_memory()) o.peak_memory_bytes = peak;
      o.oom_kills = prep_.cgroup->oom_kills();
      r.peak_tasks = prep_.cgroup->peak_tasks();
    }
  }

  Spec spec_;
  Prepared prep_;
  Started st_;  // the step's handles (pid, pidfd, pipes, start), closed here
  bool waited_ = false;
  std::vector<Output> outputs_;
};

}  // namespace

std::unique_ptr<Process> launch(const Spec& spec, Prepared prepared) {
  return std::make_unique<ProcessImpl>(spec, std::move(prepared));
}

}  // namespace glgrade::sandbox
