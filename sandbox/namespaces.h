// Namespaces of the box: all of them (user, mount, pid, net, ipc, uts, cgroup), a new session,
// no further user namespaces inside, and death with the host.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace glgrade::sandbox {

void append_namespace_args(std::vector<std::string>* args);

// Runs a trivial box as uid/gid and reports why it cannot work (empty when it does): missing
// bwrap, user namespaces disabled for unprivileged users, an unprivileged container...
std::string probe_namespaces(uid_t uid, gid_t gid);

inline constexpr const char* kBwrap = "/usr/bin/bwrap";

// The inode number of this process's pid namespace ("4026531836"), "0" if unknown. What a host
// leaves behind (cgroups, work folders) carries its pid and this, so that a later process can
// tell that host is gone: a pid only means something within its own namespace.
const std::string& own_pid_namespace();

// True when no process of our pid namespace has this pid.
bool pid_is_gone(long pid);

// True when `pid` of pid namespace `ns` is known to have exited: ours, and no such process.
bool host_is_gone(long pid, const std::string& ns);

}  // namespace glgrade::sandbox
