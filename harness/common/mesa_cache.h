// For the runner and the VRML renderer in a box that writes the shader cache
// (sandbox::ShaderCache::Mode::write, which sets GLGRADE_SHADER_CACHE_WRITE).
#pragma once

#include <string>

namespace glgrade {

// Mesa writes each compiled shader from a thread of its own ("<process>:disk$0", at the lowest
// priority), and exit() drops what that thread has not written yet: under load, most of a
// reference's shaders. Call before exiting: in a writing box it waits, at most 2 s, until every
// such thread has been asleep on its queue (a futex) twice in a row, 10 ms apart; elsewhere it
// returns at once.
void wait_for_mesa_cache_writes();

// Whether this box writes the shader cache (GLGRADE_SHADER_CACHE_WRITE): its writer thread's
// work must reach the database, so no forked child may share it (share_mesa_with_children).
bool box_writes_mesa_cache();

// A served box's server (box_server.h) may make its OSMesa context before serving, so that each
// child starts from it instead of making its own (~20 ms a run). What Mesa then holds, every child
// would inherit; these two make that safe and sound.
//
// share_mesa_with_children, in the server once its context is made: the shader cache's scratch
// database (the writable one, under MESA_SHADER_CACHE_DIR on the box's tmpfs) is read through
// /dev/null from then on, so a child's compiled shaders never reach a file the next child reads
// (the read-only databases stay: nothing can write them); shared writable mappings (the cache's
// size index) become private copies; and the condition variable Mesa's cache writer thread sleeps
// on is noted. Never in a box that writes the cache (box_writes_mesa_cache). False, with `why`,
// when the process is not in a state to share: any other thread, a mapping it cannot copy.
//
// adopt_mesa_after_fork, in each child before anything else: that writer thread is not in the
// child, and a signal of a condition variable waits for its sleepers, so the variable is made
// new (the child's first two shaders written start a writer of its own); and an exit before the
// program's own leaves at once, since Mesa's exit handler would join the absent thread.
bool share_mesa_with_children(std::string* why);
void adopt_mesa_after_fork();

}  // namespace glgrade
