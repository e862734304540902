// For the runner and the VRML renderer in a box that writes the shader cache
// (sandbox::ShaderCache::Mode::write, which sets GLGRADE_SHADER_CACHE_WRITE).
#pragma once

namespace glgrade {

// Mesa writes each compiled shader from a thread of its own ("<process>:disk$0", at the lowest
// priority), and exit() drops what that thread has not written yet: under load, most of a
// reference's shaders. Call before exiting: in a writing box it waits, at most 2 s, until every
// such thread has been asleep on its queue (a futex) twice in a row, 10 ms apart; elsewhere it
// returns at once.
void wait_for_mesa_cache_writes();

}  // namespace glgrade
