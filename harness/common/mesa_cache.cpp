#include "common/mesa_cache.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/descriptors.h"

namespace glgrade {
namespace {

// The state letter and wait channel of one of our threads, "" if it is gone.
std::string thread_state(const std::string& task) {
  std::ifstream stat(task + "/stat");
  std::string line;
  std::getline(stat, line);
  const size_t paren = line.rfind(')');
  if (paren == std::string::npos || paren + 2 >= line.size()) return "";
  std::ifstream wchan(task + "/wchan");
  std::string w;
  std::getline(wchan, w);
  return std::string(1, line[paren + 2]) + " " + w;
}

}  // namespace

bool box_writes_mesa_cache() {
  return std::getenv("GLGRADE_SHADER_CACHE_WRITE") != nullptr;
}

void wait_for_mesa_cache_writes() {
  if (!box_writes_mesa_cache()) return;
  std::vector<std::string> writers;
  std::error_code ec;
  for (const auto& t : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream comm(t.path() / "comm");
    std::string name;
    std::getline(comm, name);
    if (name.find("disk$") != std::string::npos) writers.push_back(t.path().string());
  }
  int idle_in_a_row = 0;
  for (int i = 0; i < 200 && !writers.empty() && idle_in_a_row < 2; ++i) {
    bool idle = true;
    for (const std::string& w : writers) {
      const std::string st = thread_state(w);
      if (!st.empty() && !(st[0] == 'S' && st.find("futex") != std::string::npos)) idle = false;
    }
    idle_in_a_row = idle ? idle_in_a_row + 1 : 0;
    timespec ts{0, 10 * 1000 * 1000};
    ::nanosleep(&ts, nullptr);
  }
}

namespace {

bool under(const std::string& path, const std::string& folder) {
  return !folder.empty() && path.size() > folder.size() &&
         path.compare(0, folder.size(), folder) == 0 && path[folder.size()] == '/';
}

struct Mapping {
  uintptr_t start = 0, end = 0;
  int prot = 0;
  std::string path;
};

// Every shared mapping that is writable or lies under `scratch`, from /proc/self/maps (read
// whole before anything is remapped).
std::vector<Mapping> shared_mappings(const std::string& scratch) {
  std::vector<Mapping> out;
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    unsigned long start = 0, end = 0;
    char perms[5] = {};
    int path_at = 0;
    if (std::sscanf(line.c_str(), "%lx-%lx %4s %*s %*s %*s %n", &start, &end, perms, &path_at) < 3)
      continue;
    if (perms[3] != 's') continue;
    Mapping m{start, end, 0, path_at > 0 ? line.substr(path_at) : ""};
    if (perms[0] == 'r') m.prot |= PROT_READ;
    if (perms[1] == 'w') m.prot |= PROT_WRITE;
    if (perms[2] == 'x') m.prot |= PROT_EXEC;
    if ((m.prot & PROT_WRITE) || under(m.path, scratch)) out.push_back(m);
  }
  return out;
}

// The mapping's bytes, now in private memory at the same address: each forked child writes
// its own copy.
bool make_private(const Mapping& m) {
  const size_t len = m.end - m.start;
  void* at = reinterpret_cast<void*>(m.start);
  if (!(m.prot & PROT_READ) && ::mprotect(at, len, m.prot | PROT_READ) != 0) return false;
  void* copy = ::mmap(nullptr, len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (copy == MAP_FAILED) return false;
  std::memcpy(copy, at, len);
  const bool ok = ::mmap(at, len, PROT_READ | PROT_WRITE, MAP_FIXED | MAP_PRIVATE | MAP_ANONYMOUS,
                         -1, 0) == at;
  if (ok) {
    std::memcpy(at, copy, len);
    ::mprotect(at, len, m.prot);
  }
  ::munmap(copy, len);
  return ok;
}

}  // namespace

namespace {

// The condition variable Mesa's disk-cache writer sleeps on in the server (set once, before
// the first fork; every child has its copy).
pthread_cond_t* g_writer_cond = nullptr;

// The futex word a sleeping thread waits on, from /proc/self/task/<tid>/syscall
// ("202 0xADDR 0xOP ..."), or 0 when it is not in futex(2).
uintptr_t futex_word(const std::string& task) {
  std::ifstream in(task + "/syscall");
  long nr = -1;
  unsigned long addr = 0;
  if (!(in >> nr) || nr != SYS_futex || !(in >> std::hex >> addr)) return 0;
  return addr;
}

// glibc's pthread_cond_wait sleeps on __g_signals[0] or [1] of the variable (8-byte aligned);
// which one the alignment says. A variable with no waiter counted (__wrefs holds their number
// above three flag bits) is not the one: nullptr.
pthread_cond_t* cond_of(uintptr_t word) {
  const uintptr_t at = offsetof(pthread_cond_t, __data.__g_signals);
  for (const uintptr_t g : {0u, 1u}) {
    const uintptr_t base = word - at - g * sizeof(unsigned);
    if (base % alignof(pthread_cond_t) != 0) continue;
    auto* c = reinterpret_cast<pthread_cond_t*>(base);
    return (c->__data.__wrefs >> 3) > 0 ? c : nullptr;
  }
  return nullptr;
}

}  // namespace

bool share_mesa_with_children(std::string* why) {
  const char* dir = std::getenv("MESA_SHADER_CACHE_DIR");
  const std::string scratch = dir ? std::filesystem::path(dir).lexically_normal().string() : "";
  for (const int fd : open_descriptors(3)) {
    char target[4096];
    const std::string link = "/proc/self/fd/" + std::to_string(fd);
    const ssize_t n = ::readlink(link.c_str(), target, sizeof target - 1);
    if (n <= 0) continue;
    target[n] = 0;
    if (!under(target, scratch)) continue;
    const int null = ::open("/dev/null", O_RDONLY);
    const bool ok = null >= 0 && ::dup2(null, fd) == fd;
    if (null >= 0) ::close(null);
    if (!ok) {
      *why = "cannot put /dev/null in place of " + std::string(target);
      return false;
    }
  }
  for (const Mapping& m : shared_mappings(scratch))
    if (!make_private(m)) {
      *why = "cannot copy the shared mapping of " + (m.path.empty() ? "memory" : m.path);
      return false;
    }
  const std::string self = std::to_string(::syscall(SYS_gettid));
  std::error_code ec;
  for (const auto& t : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    if (t.path().filename() == self) continue;
    std::ifstream comm(t.path() / "comm");
    std::string name;
    std::getline(comm, name);
    if (name.find("disk$") == std::string::npos || g_writer_cond) {
      *why = "a thread of Mesa's other than its one cache writer: \"" + name + "\"";
      return false;
    }
    // Just started, it may not sleep yet: a few looks, 1 ms apart.
    uintptr_t word = 0;
    for (int i = 0; i < 100 && !(word = futex_word(t.path().string())); ++i) ::usleep(1000);
    g_writer_cond = word ? cond_of(word) : nullptr;
    if (!g_writer_cond) {
      *why = "Mesa's cache writer does not sleep on a condition variable";
      return false;
    }
  }
  return true;
}

namespace {
void leave_now(int status, void*) {
  std::fflush(nullptr);
  ::_exit(status);
}
}  // namespace

void adopt_mesa_after_fork() {
  if (g_writer_cond) ::pthread_cond_init(g_writer_cond, nullptr);
  ::on_exit(leave_now, nullptr);
}

}  // namespace glgrade
