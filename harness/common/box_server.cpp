// A served box's server (sandbox/served.h): its process has loaded every library (and, for the
// runner, warmed tcc), and forks one child per request line; the child goes on as a process
// started for that request would. Between children it makes the box as it was: every other
// process killed and reaped, /tmp and /dev/shm emptied.
#include <dirent.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <malloc.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "box_server.h"
#include "descriptors.h"

namespace glgrade {
namespace {

constexpr int kStatusFd = 4;  // sandbox::kServedStatusFd
// A step that leaves more than this in /tmp (empty files cost no space) makes the box not
// worth cleaning: it is reported unclean and the host starts another.
constexpr long kMaxEntries = 20000;

// A request names a student's files (and their definitions that collide with the C library's):
// read into this one buffer, never the heap, and wiped once the child has its copy, so that the
// next student's child, which gets a copy of this process's memory, finds none of it. Nothing
// else of a run comes into this process's memory but on a wiped stack (remove_inside).
char g_request[64 << 10];

size_t read_request(int fd) {
  size_t len = 0;
  while (len < sizeof g_request) {
    char c;
    ssize_t n = ::read(fd, &c, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || c == '\n') break;
    g_request[len++] = c;
  }
  return len;
}

// Whether any process but the box's init and this one is left (zombies included).
bool others_alive(pid_t self) {
  DIR* d = ::opendir("/proc");
  if (!d) return true;
  bool any = false;
  while (dirent* e = ::readdir(d)) {
    char* end = nullptr;
    const long pid = std::strtol(e->d_name, &end, 10);
    if (end == e->d_name || *end || pid == 1 || pid == self) continue;
    any = true;
    break;
  }
  ::closedir(d);
  return any;
}

// SIGKILL to every process of the box that is not its init or this one; orphans come to this
// process (a child subreaper), which reaps them. Forks racing the kill are caught by the next
// round.
bool kill_the_rest(pid_t self) {
  for (int round = 0; round < 200; ++round) {
    ::kill(-1, SIGKILL);
    while (::waitpid(-1, nullptr, WNOHANG) > 0) {
    }
    if (!others_alive(self)) return true;
    ::usleep(1000);
  }
  return false;
}

long g_entries = 0;

struct Dirent64 {
  ino64_t d_ino;
  off64_t d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[];
};

// Everything inside the folder `dir` refers to removed, links not followed, folders a run may
// have chmod'ed shut opened again first. The names (a run's to choose: a message for the next
// program) pass only through `buf`, on this stack, wiped before it returns: none stays in the
// memory the next child copies. Readdir while removing may skip entries: passes are made until
// one finds none.
bool remove_inside(int dir, int depth) {
  char buf[8192];
  bool ok = depth <= 64;
  for (int pass = 0; ok && pass < 1000; ++pass) {
    bool removed_any = false;
    if (::lseek(dir, 0, SEEK_SET) != 0) ok = false;
    for (long n; ok && (n = ::syscall(SYS_getdents64, dir, buf, sizeof buf)) != 0;) {
      if (n < 0) {
        ok = false;
        break;
      }
      for (long off = 0; ok && off < n;) {
        const auto* d = reinterpret_cast<const Dirent64*>(buf + off);
        off += d->d_reclen;
        if (!std::strcmp(d->d_name, ".") || !std::strcmp(d->d_name, "..")) continue;
        if (++g_entries > kMaxEntries) ok = false;
        unsigned char type = d->d_type;
        struct stat st {};
        if (type == DT_UNKNOWN && ::fstatat(dir, d->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0)
          type = S_ISDIR(st.st_mode) ? DT_DIR : DT_REG;
        if (type == DT_DIR) {
          ::fchmodat(dir, d->d_name, 0700, 0);
          const int sub = ::openat(dir, d->d_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
          if (sub < 0) {
            ok = false;
          } else {
            ok = remove_inside(sub, depth + 1) && ok;
            ::close(sub);
          }
          if (ok && ::unlinkat(dir, d->d_name, AT_REMOVEDIR) != 0) ok = false;
        } else if (ok && ::unlinkat(dir, d->d_name, 0) != 0) {
          ok = false;
        }
        removed_any = true;
      }
    }
    if (!removed_any) break;
  }
  explicit_bzero(buf, sizeof buf);
  return ok;
}

// Everything inside `path` removed, `path` itself kept with `mode`.
bool empty_folder(const char* path, mode_t mode) {
  const int dir = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (dir < 0) return errno == ENOENT;
  ::fchmod(dir, 0700);
  g_entries = 0;
  const bool ok = remove_inside(dir, 0);
  ::fchmod(dir, mode);
  ::close(dir);
  return ok;
}

struct BoxFolders {
  mode_t tmp = 01777, home = 0755, shm = 01777;
};

bool make_box_clean(pid_t self, const BoxFolders& f) {
  bool ok = kill_the_rest(self);  // /proc's names are pids: nothing of the run's
  ok = empty_folder("/tmp", f.tmp) && ok;
  ok = ::mkdir("/tmp/home", f.home) == 0 && ok;
  ok = empty_folder("/dev/shm", f.shm) && ok;
  return ok;
}

// llvmpipe's first context initialises LLVM's X86 target, which registers a few hundred passes,
// each behind a call_once that wakes a futex: a system call apiece in every child. Done here,
// once, it is LLVM's static registries only (no Mesa state, thread or descriptor), the same for
// every child. Looked up, not linked: Mesa brought libLLVM, and another target's names are
// simply not there. 300 bursts' tcc runs: the child's context 25.2, 23.7 -> 19.8, 19.3 ms.
void initialise_llvm_target() {
  for (const char* name : {"LLVMInitializeX86TargetInfo", "LLVMInitializeX86Target",
                           "LLVMInitializeX86TargetMC", "LLVMInitializeX86AsmPrinter"})
    if (void* f = ::dlsym(RTLD_DEFAULT, name)) reinterpret_cast<void (*)()>(f)();
}

void report(const nlohmann::json& j) {
  const std::string line = "done " + j.dump() + "\n";
  size_t done = 0;
  while (done < line.size()) {
    ssize_t n = ::write(kStatusFd, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) std::_Exit(70);  // the host is gone
    done += static_cast<size_t>(n);
  }
}

}  // namespace

std::string serve_runs() {
  // Not dumpable: a child (same UID) cannot open /proc/<this>/mem, fd/ or environ.
  ::prctl(PR_SET_DUMPABLE, 0);
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  const pid_t self = ::getpid();
  BoxFolders f;
  struct stat st {};
  if (::stat("/tmp", &st) == 0) f.tmp = st.st_mode & 07777;
  if (::stat("/tmp/home", &st) == 0) f.home = st.st_mode & 07777;
  if (::stat("/dev/shm", &st) == 0) f.shm = st.st_mode & 07777;
  // What the server's start-up freed goes back to the kernel: a child's allocations there would
  // each copy a page the server wrote (a fault per 4 KiB page) instead of taking fresh memory,
  // which malloc asks in huge pages (GLIBC_TUNABLES, run/steps.cpp). A 300 burst's tcc runs: the
  // child's context 26.6 -> 25.2 and 23.7 ms (medians of two bursts), their CPU 70.9 -> 68.6, 66.6.
  malloc_trim(0);
  initialise_llvm_target();
  // What the server opened before serving (Mesa's shader databases, made safe to share by
  // share_mesa_with_children) each child keeps at the same numbers: Mesa reads them by number,
  // and a closed one would be the next file the program opens.
  const std::vector<int> kept = open_descriptors(kStatusFd + 1);
  for (;;) {
    const size_t len = read_request(0);
    if (len == 0) std::exit(0);  // the host closed the box's requests
    const pid_t child = ::fork();
    if (child < 0) {
      explicit_bzero(g_request, len);
      report({{"exited", false}, {"signal", SIGKILL}, {"clean", false}, {"error", "fork"}});
      continue;
    }
    if (child == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != self) std::_Exit(70);
      ::prctl(PR_SET_DUMPABLE, 1);  // as a runner started for it would be
      ::prctl(PR_SET_CHILD_SUBREAPER, 0);
      const int null = ::open("/dev/null", O_RDONLY);
      if (null < 0 || ::dup2(null, 0) < 0) std::_Exit(70);
      // The status channel, null, everything else but what the server kept.
      unsigned from = kStatusFd;
      for (const int k : kept) {
        const unsigned fd = static_cast<unsigned>(k);
        if (fd > from) ::syscall(SYS_close_range, from, fd - 1, 0);
        from = fd + 1;
      }
      ::syscall(SYS_close_range, from, ~0u, 0);
      return std::string(g_request, len);
    }
    explicit_bzero(g_request, len);
    int status = 0;
    rusage ru{};
    while (::wait4(child, &status, 0, &ru) < 0 && errno == EINTR) {
    }
    const bool clean = make_box_clean(self, f);
    const double cpu = ru.ru_utime.tv_sec + ru.ru_utime.tv_usec / 1e6 + ru.ru_stime.tv_sec +
                       ru.ru_stime.tv_usec / 1e6;
    report({{"exited", WIFEXITED(status)},
            {"code", WIFEXITED(status) ? WEXITSTATUS(status) : -1},
            {"signal", WIFSIGNALED(status) ? WTERMSIG(status) : 0},
            {"cpu_seconds", cpu},
            {"maxrss_kb", ru.ru_maxrss},
            {"clean", clean}});
  }
}

}  // namespace glgrade
