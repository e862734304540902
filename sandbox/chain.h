// The launch chain of a sandboxed step:
//   host (root) --fork--> child: enters the step's cgroups, sets rlimits, drops to the slot's
//   dedicated UID, sets NO_NEW_PRIVS --execve, environment = the step's only--> bwrap (user, pid,
//   net... namespaces, mounts) --loads the seccomp program, execs--> the step's argv[0].
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "sandbox/sandbox.h"

namespace glgrade::sandbox {

inline constexpr uid_t kSlotUidBase = 61000;
inline constexpr int kMaxSlots = 1000;
// Every box that writes the shader database (ShaderCache::Mode::write: the installation's own
// references) runs as this one UID, outside every slot's, whatever its slot: the database is
// then writable by it alone (and the host), never by a student's box or another user of the
// host (shader_cache.h). Two references rendering at once share it: the installation's own
// programs, each in its own box and cgroup.
inline constexpr uid_t kShaderWriterUid = kSlotUidBase + kMaxSlots;

uid_t slot_uid(int slot);

// The environment of a sandboxed step: Spec::env plus the box's defaults for what it leaves out
// (HOME, TMPDIR, PATH, LP_NUM_THREADS, MALLOC_ARENA_MAX). Mesa's shader cache is the one
// `shader_cache` says (shader_cache.h): every MESA_SHADER_CACHE_*, MESA_DISK_CACHE_* and
// MESA_GLSL_CACHE_* of `env` is dropped, so that a step cannot point Mesa at a cache the
// sandbox did not give it.
std::vector<std::string> box_environment(const std::vector<std::string>& env,
                                         const ShaderCache& shader_cache = {});

// The full bwrap command line for a step (argv[0] is bwrap). seccomp_fd is the descriptor
// number the program will be found at in bwrap.
std::string bwrap_command(const Spec& spec, int seccomp_fd, std::vector<std::string>* argv);

}  // namespace glgrade::sandbox
