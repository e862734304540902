// The box's file system, as bubblewrap arguments.
//
//   /usr                read-only (the compiler, Mesa, GLU), with /lib /lib64 /bin /sbin links
//   /etc/ld.so.cache    read-only (only this file of /etc: no passwd, no shadow, no hosts)
//   /proc               a new proc for the box's own pid namespace
//   /dev                bwrap's minimal devices (null, zero, full, random, urandom, tty)
//   /tmp                a fresh tmpfs of Limits::box_bytes: the only writable place of the box,
//                       also HOME (/tmp/home) and TMPDIR
//   Spec::binds         host paths (the work directory, the runtime), read-only unless asked
//   /                   bwrap's root tmpfs, remounted read-only at the end
#pragma once

#include <string>
#include <vector>

#include "sandbox/sandbox.h"

namespace glgrade::sandbox {

inline constexpr const char* kBoxHome = "/tmp/home";
inline constexpr const char* kBoxTmp = "/tmp";

// Appends the mount arguments; returns what is wrong with the binds (empty when fine).
std::string append_mount_args(const Spec& spec, std::vector<std::string>* args);

// A box path must be absolute and normalised (no "..", no "//", no trailing "/"), since bwrap
// would otherwise create surprising mount points.
bool valid_box_path(const std::string& p);

}  // namespace glgrade::sandbox
