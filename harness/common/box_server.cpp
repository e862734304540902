// A served box's server (sandbox/served.h): its process has loaded every library (and, for the
// runner, warmed tcc), and forks one child per request line; the child goes on as a process
// started for that request would. Between children it makes the box as it was: every other
// process killed and reaped, /tmp and /dev/shm emptied.
#include <dirent.h>
#include <fcntl.h>
#include <ftw.h>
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

#include "box_server.h"

namespace glgrade {
namespace {

constexpr int kStatusFd = 4;  // sandbox::kServedStatusFd
// A step that leaves more than this in /tmp (empty files cost no space) makes the box not
// worth cleaning: it is reported unclean and the host starts another.
constexpr long kMaxEntries = 20000;

// A request names a student's files (and their definitions that collide with the C library's):
// read into this one buffer, never the heap, and wiped once the child has its copy, so that the
// next student's child, which gets a copy of this process's memory, finds none of it. Nothing
// else of a run comes into this process (remove_files).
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
int remove_entry(const char* path, const struct stat*, int type, FTW*) {
  if (++g_entries > kMaxEntries) return 1;
  if (type == FTW_DP || type == FTW_D || type == FTW_DNR) return ::rmdir(path) == 0 ? 0 : 1;
  return ::unlink(path) == 0 ? 0 : 1;
}

// A folder a step may have chmod'ed shut: opened again, all the way down, before the removal.
void open_up(const std::string& dir, int depth) {
  if (depth > 64 || g_entries > kMaxEntries) return;
  ::chmod(dir.c_str(), 0700);
  DIR* d = ::opendir(dir.c_str());
  if (!d) return;
  while (dirent* e = ::readdir(d)) {
    if (!std::strcmp(e->d_name, ".") || !std::strcmp(e->d_name, "..")) continue;
    ++g_entries;
    if (e->d_type == DT_DIR) open_up(dir + "/" + e->d_name, depth + 1);
  }
  ::closedir(d);
}

// Everything inside `dir` removed, `dir` itself kept with `mode`.
bool empty_folder(const char* dir, mode_t mode) {
  struct stat st {};
  if (::lstat(dir, &st) != 0) return errno == ENOENT;
  g_entries = 0;
  open_up(dir, 0);
  DIR* d = ::opendir(dir);
  if (!d) return false;
  bool ok = true;
  while (dirent* e = ::readdir(d)) {
    if (!std::strcmp(e->d_name, ".") || !std::strcmp(e->d_name, "..")) continue;
    const std::string p = std::string(dir) + "/" + e->d_name;
    if (::nftw(p.c_str(), remove_entry, 16, FTW_DEPTH | FTW_PHYS) != 0) ok = false;
  }
  ::closedir(d);
  ::chmod(dir, mode);
  return ok;
}

struct BoxFolders {
  mode_t tmp = 01777, home = 0755, shm = 01777;
};

// The files go in a child of this process: their names (a run's to choose: a message for the
// next run) then pass through that child's memory, never this one's, which the next run copies.
bool remove_files(const BoxFolders& f) {
  const pid_t cleaner = ::fork();
  if (cleaner < 0) return false;
  if (cleaner == 0) {
    bool ok = empty_folder("/tmp", f.tmp);
    ok = ::mkdir("/tmp/home", f.home) == 0 && ok;
    ok = empty_folder("/dev/shm", f.shm) && ok;
    std::_Exit(ok ? 0 : 1);
  }
  int status = 0;
  while (::waitpid(cleaner, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

bool make_box_clean(pid_t self, const BoxFolders& f) {
  const bool killed = kill_the_rest(self);  // /proc's names are pids: nothing of the run's
  return remove_files(f) && killed;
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
      ::syscall(SYS_close_range, 4u, ~0u, 0);  // the status channel, and null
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
