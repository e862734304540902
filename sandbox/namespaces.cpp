#include "sandbox/namespaces.h"

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "sandbox/privilege.h"

namespace glgrade::sandbox {

void append_namespace_args(std::vector<std::string>* a) {
  // --unshare-all only *tries* the user namespace; ask for it outright so that a machine without
  // one fails instead of quietly running without it.
  for (const char* x : {"--unshare-all", "--unshare-user", "--disable-userns", "--die-with-parent",
                        "--new-session", "--hostname", "box", "--cap-drop", "ALL"}) {
    a->emplace_back(x);
  }
}

std::string probe_namespaces(uid_t uid, gid_t gid) {
  if (::access(kBwrap, X_OK) != 0) return std::string(kBwrap) + " is missing (apt install bubblewrap)";
  int err[2];
  if (::pipe2(err, O_CLOEXEC) != 0) return "pipe failed";
  pid_t pid = ::fork();
  if (pid == 0) {
    int devnull = ::open("/dev/null", O_RDWR);
    ::dup2(devnull, 0);
    ::dup2(devnull, 1);
    ::dup2(err[1], 2);
    ::syscall(SYS_close_range, 3, ~0u, 0);
    if (can_switch_uid() && uid != ::geteuid()) {
      if (::setgroups(0, nullptr) || ::setresgid(gid, gid, gid) || ::setresuid(uid, uid, uid) ||
          drop_all_capabilities() != 0) {
        _exit(126);
      }
    }
    ::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0);
    const char* argv[] = {kBwrap, "--unshare-all", "--unshare-user", "--disable-userns",
                          "--die-with-parent", "--new-session", "--ro-bind", "/usr", "/usr",
                          "--symlink", "usr/lib", "/lib", "--symlink", "usr/lib64", "/lib64",
                          "--proc", "/proc", "--dev", "/dev", "--tmpfs", "/tmp", "--",
                          "/usr/bin/true", nullptr};
    const char* envp[] = {nullptr};
    ::execve(kBwrap, const_cast<char**>(argv), const_cast<char**>(envp));
    _exit(127);
  }
  ::close(err[1]);
  std::string msg;
  char buf[512];
  ssize_t n;
  while ((n = ::read(err[0], buf, sizeof buf)) > 0 && msg.size() < 4096) msg.append(buf, n);
  ::close(err[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  while (!msg.empty() && msg.back() == '\n') msg.pop_back();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 126) {
    return "cannot switch to the slot UID " + std::to_string(uid);
  }
  return "bubblewrap cannot create a box as uid " + std::to_string(uid) +
         " (user namespaces disabled or an unprivileged container?)" +
         (msg.empty() ? "" : ": " + msg);
}

const std::string& own_pid_namespace() {
  static const std::string ns = [] {
    char link[64] = {};
    const ssize_t n = ::readlink("/proc/self/ns/pid", link, sizeof link - 1);
    const std::string s = n > 0 ? std::string(link, n) : "";  // "pid:[4026531836]"
    const size_t a = s.find('['), b = s.find(']');
    return a != std::string::npos && b != std::string::npos ? s.substr(a + 1, b - a - 1) : "0";
  }();
  return ns;
}

bool pid_is_gone(long pid) {
  return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

bool host_is_gone(long pid, const std::string& ns) {
  return ns == own_pid_namespace() && pid_is_gone(pid);
}

}  // namespace glgrade::sandbox
