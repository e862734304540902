// The memory accounting this host can give a sandboxed launch, found from the host itself
// (not through sandbox/cgroups.cpp), so that tests assert on what the machine really has:
// "cgroup2" on a unified hierarchy whose memory and pids controllers reach our group's
// children, "cgroup1" with writable v1 memory and pids hierarchies, "rlimit" otherwise.
#pragma once

#include <linux/magic.h>
#include <sys/statfs.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

namespace glgrade::host {

inline std::string host_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Our group in the hierarchy whose /proc/self/cgroup entry lists `controller` ("" for v2).
inline std::string host_own_group(const std::string& controller) {
  std::istringstream in(host_file("/proc/self/cgroup"));
  for (std::string line; std::getline(in, line);) {
    const size_t a = line.find(':'), b = line.find(':', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string list = "," + line.substr(a + 1, b - a - 1) + ",";
    if (controller.empty() ? list == ",," : list.find("," + controller + ",") != std::string::npos)
      return line.substr(b + 1);
  }
  return "";
}

inline std::string host_v1_mount(const std::string& controller) {
  std::istringstream in(host_file("/proc/self/mounts"));
  for (std::string dev, dir, type, opts, rest; in >> dev >> dir >> type >> opts;) {
    std::getline(in, rest);
    if (type == "cgroup" && ("," + opts + ",").find("," + controller + ",") != std::string::npos)
      return dir;
  }
  return "";
}

inline bool host_is_cgroup2() {
  struct statfs s {};
  return ::statfs("/sys/fs/cgroup", &s) == 0 && s.f_type == CGROUP2_SUPER_MAGIC;
}

// Our own group's folder: in the unified hierarchy on cgroup v2, else in the v1 hierarchy of
// `controller` ("" when that hierarchy is not mounted).
inline std::string host_group_dir(const std::string& controller) {
  const bool v2 = host_is_cgroup2();
  const std::string mount = v2 ? "/sys/fs/cgroup" : host_v1_mount(controller);
  if (mount.empty()) return "";
  const std::string own = host_own_group(v2 ? "" : controller);
  return mount + (own == "/" ? "" : own);
}

inline std::string host_memory_accounting() {
  if (host_is_cgroup2()) {
    const std::string own = host_own_group("");
    const std::string dir = host_group_dir("");
    auto has = [](const std::string& list) {
      return (" " + list).find(" memory") != std::string::npos &&
             (" " + list).find(" pids") != std::string::npos;
    };
    // A group with processes of its own (ours) cannot enable controllers for its children;
    // the root group can.
    if (has(host_file(dir + "/cgroup.subtree_control")) ||
        (own == "/" && has(host_file(dir + "/cgroup.controllers"))))
      return "cgroup2";
    return "rlimit";
  }
  for (const char* c : {"memory", "pids"}) {
    const std::string dir = host_group_dir(c);
    if (dir.empty() || ::access(dir.c_str(), W_OK) != 0) return "rlimit";
  }
  return "cgroup1";
}

}  // namespace glgrade::host
