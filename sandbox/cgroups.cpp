#include "sandbox/cgroups.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "sandbox/namespaces.h"

#ifndef CGROUP2_SUPER_MAGIC
#define CGROUP2_SUPER_MAGIC 0x63677270
#endif

namespace glgrade::sandbox {

std::string read_small_file(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {};
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(fd, buf, sizeof buf)) > 0 && out.size() < (1 << 20)) out.append(buf, n);
  ::close(fd);
  return out;
}

namespace {

bool write_file(const std::string& path, const std::string& value) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return false;
  bool ok = ::write(fd, value.data(), value.size()) == static_cast<ssize_t>(value.size());
  ::close(fd);
  return ok;
}

// "key value" lines (memory.oom_control, pids.events, memory.events, cpu.stat).
long keyed_value(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  std::string k;
  long v;
  while (in >> k >> v) {
    if (k == key) return v;
  }
  return -1;
}

// Mount point of the v1 hierarchy carrying `controller`, from /proc/self/mountinfo.
std::string v1_mount(const std::string& controller) {
  std::ifstream in("/proc/self/mountinfo");
  std::string line;
  while (std::getline(in, line)) {
    auto sep = line.find(" - ");
    if (sep == std::string::npos) continue;
    std::istringstream pre(line.substr(0, sep)), post(line.substr(sep + 3));
    std::string id, parent, devno, root, mountpoint, fstype, source, opts;
    pre >> id >> parent >> devno >> root >> mountpoint;
    post >> fstype >> source >> opts;
    if (fstype != "cgroup") continue;
    std::istringstream o(opts);
    std::string opt;
    while (std::getline(o, opt, ',')) {
      if (opt == controller) return mountpoint;
    }
  }
  return {};
}

// The host's own group in the hierarchy whose /proc/self/cgroup controller list has `name`
// ("" for the v2 line "0::/path").
std::string own_path(const std::string& name) {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line)) {
    auto a = line.find(':'), b = line.find(':', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    std::string ctrls = line.substr(a + 1, b - a - 1), path = line.substr(b + 1);
    if (name.empty() ? ctrls.empty() : false) return path;
    std::istringstream c(ctrls);
    std::string ctrl;
    while (std::getline(c, ctrl, ',')) {
      if (!name.empty() && ctrl == name) return path;
    }
  }
  return {};
}

// Groups left behind by a host that died (its pid no longer exists) are emptied and removed.
// Emptied: when a host dies while one of its boxes starts, bwrap's --die-with-parent can miss
// (its pid 1 sets PR_SET_PDEATHSIG after the outer bwrap is gone, bubblewrap issue #633) and the
// box's pid 1 sleeps on for ever in the dead host's group; its group is the one handle on it.
// Only a host of our own pid namespace can be known dead by its pid: the name carries the
// namespace, and a group of another namespace's host is never emptied (at most removed if empty).
void sweep_stale(const std::string& parent) {
  DIR* d = ::opendir(parent.c_str());
  if (!d) return;
  while (dirent* e = ::readdir(d)) {
    long pid = 0, n = 0;
    char ns[32] = {};
    const int got = std::sscanf(e->d_name, "glgrade-%ld-%ld-%31[0-9]", &pid, &n, ns);
    if (got < 1 || !pid_is_gone(pid)) continue;
    const std::string dir = parent + "/" + e->d_name;
    if (got < 3 || own_pid_namespace() != ns) {
      ::rmdir(dir.c_str());
      continue;
    }
    for (int round = 0; round < 100 && ::rmdir(dir.c_str()) != 0 && errno == EBUSY; ++round) {
      std::istringstream tasks(read_small_file(dir + "/cgroup.procs"));
      for (pid_t task; tasks >> task;) ::kill(task, SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  ::closedir(d);
}

std::string unique_name() {
  static std::atomic<unsigned> counter{0};
  return "glgrade-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
         own_pid_namespace();
}

std::string make_group(const std::string& mount, const std::string& own, const std::string& name,
                       std::string* why) {
  if (mount.empty()) return {};
  std::string parent = mount + (own == "/" ? "" : own);
  sweep_stale(parent);
  std::string dir = parent + "/" + name;
  if (::mkdir(dir.c_str(), 0700) != 0) {
    *why = "cannot create " + dir + ": " + std::strerror(errno);
    return {};
  }
  return dir;
}

}  // namespace

std::unique_ptr<Cgroup> Cgroup::create(const Limits& limits, std::string* why_not) {
  std::string why;
  std::unique_ptr<Cgroup> cg(new Cgroup());
  const std::string name = unique_name();
  struct statfs sfs {};
  if (::statfs("/sys/fs/cgroup", &sfs) == 0 && sfs.f_type == CGROUP2_SUPER_MAGIC) {
    std::string own = own_path("");
    std::string parent = "/sys/fs/cgroup" + (own == "/" ? "" : own);
    std::string have = read_small_file(parent + "/cgroup.subtree_control");
    if (have.find("memory") == std::string::npos || have.find("pids") == std::string::npos) {
      // Enabling controllers for children only works in a group without processes of its own.
      write_file(parent + "/cgroup.subtree_control", "+memory +pids +cpu");
      have = read_small_file(parent + "/cgroup.subtree_control");
    }
    if (have.find("memory") == std::string::npos || have.find("pids") == std::string::npos) {
      *why_not = "cgroup v2: memory and pids controllers are not delegated to " + parent;
      return nullptr;
    }
    std::string dir = make_group("/sys/fs/cgroup", own, name, &why);
    if (dir.empty()) {
      *why_not = why;
      return nullptr;
    }
    cg->v2_ = true;
    cg->memory_ = cg->pids_ = cg->cpu_ = dir;
    bool ok = write_file(dir + "/memory.max", std::to_string(limits.memory_bytes)) &&
              write_file(dir + "/pids.max", std::to_string(limits.processes));
    write_file(dir + "/memory.swap.max", "0");
    write_file(dir + "/cpu.weight", std::to_string(limits.cpu_weight));  // only with +cpu
    if (!ok) {
      *why_not = "cgroup v2: cannot set limits in " + dir;
      return nullptr;
    }
  } else {
    cg->memory_ = make_group(v1_mount("memory"), own_path("memory"), name, &why);
    if (!cg->memory_.empty()) {
      cg->pids_ = make_group(v1_mount("pids"), own_path("pids"), name, &why);
    }
    if (cg->memory_.empty() || cg->pids_.empty()) {
      *why_not = why.empty() ? "no writable cgroup v1 memory and pids hierarchies" : why;
      return nullptr;
    }
    cg->cpu_ = make_group(v1_mount("cpuacct"), own_path("cpuacct"), name, &why);
    const std::string shares = std::to_string(std::max(2, limits.cpu_weight * 1024 / 100));
    const std::string cpu_mount = v1_mount("cpu");
    if (!cg->cpu_.empty() && cpu_mount == v1_mount("cpuacct")) {
      write_file(cg->cpu_ + "/cpu.shares", shares);  // cpu,cpuacct mounted together
    } else if (!cpu_mount.empty()) {
      std::string ignored;  // without it the step only keeps the host's priority
      cg->weight_ = make_group(cpu_mount, own_path("cpu"), name, &ignored);
      if (!cg->weight_.empty() && !write_file(cg->weight_ + "/cpu.shares", shares)) {
        ::rmdir(cg->weight_.c_str());
        cg->weight_.clear();
      }
    }
    bool ok = write_file(cg->memory_ + "/memory.limit_in_bytes",
                         std::to_string(limits.memory_bytes)) &&
              write_file(cg->pids_ + "/pids.max", std::to_string(limits.processes));
    // Without this, swap would let the step exceed its limit (where swap exists).
    write_file(cg->memory_ + "/memory.memsw.limit_in_bytes", std::to_string(limits.memory_bytes));
    if (!ok) {
      *why_not = "cgroup v1: cannot set limits in " + cg->memory_ + " / " + cg->pids_;
      return nullptr;
    }
  }
  for (const std::string* dir : {&cg->memory_, &cg->pids_, &cg->cpu_, &cg->weight_}) {
    if (dir->empty()) continue;
    if (cg->v2_ && dir != &cg->memory_) break;
    int fd = ::open((*dir + "/cgroup.procs").c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) {
      *why_not = "cannot open " + *dir + "/cgroup.procs: " + std::strerror(errno);
      return nullptr;
    }
    cg->procs_fds_.push_back(fd);
  }
  return cg;
}

Cgroup::~Cgroup() {
  for (int fd : procs_fds_) ::close(fd);
  kill_all();
  for (const std::string* dir : {&weight_, &cpu_, &pids_, &memory_}) {
    if (dir->empty()) continue;
    // The last tasks of a dying pid namespace can take a moment to leave the group.
    for (int i = 0; i < 200 && ::rmdir(dir->c_str()) != 0 && errno == EBUSY; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (v2_) break;
  }
}

double Cgroup::cpu_seconds() const {
  if (v2_) {
    long usec = keyed_value(read_small_file(cpu_ + "/cpu.stat"), "usage_usec");
    return usec < 0 ? -1 : usec / 1e6;
  }
  if (cpu_.empty()) return -1;
  std::string ns = read_small_file(cpu_ + "/cpuacct.usage");
  return ns.empty() ? -1 : std::stod(ns) / 1e9;
}

uint64_t Cgroup::peak_memory() const {
  std::string s = read_small_file(memory_ + (v2_ ? "/memory.peak" : "/memory.max_usage_in_bytes"));
  return s.empty() ? 0 : std::stoull(s);
}

bool Cgroup::reset_peak_memory() {
  return !v2_ && write_file(memory_ + "/memory.max_usage_in_bytes", "0");
}

long Cgroup::oom_kills() const {
  long n = keyed_value(read_small_file(memory_ + (v2_ ? "/memory.events" : "/memory.oom_control")),
                       "oom_kill");
  return n < 0 ? 0 : n;
}

int Cgroup::peak_tasks() const {
  std::string s = read_small_file(pids_ + "/pids.peak");
  return s.empty() ? 0 : std::stoi(s);
}

bool Cgroup::empty() const { return read_small_file(pids_ + "/cgroup.procs").empty(); }

void Cgroup::kill_all() {
  if (v2_ && write_file(pids_ + "/cgroup.kill", "1")) {
    for (int i = 0; i < 200 && !empty(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return;
  }
  // pids.max bounds how many tasks can appear while we sweep, so this converges.
  for (int round = 0; round < 400; ++round) {
    std::istringstream in(read_small_file(pids_ + "/cgroup.procs"));
    pid_t pid;
    bool any = false;
    while (in >> pid) {
      ::kill(pid, SIGKILL);
      any = true;
    }
    if (!any) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace glgrade::sandbox
