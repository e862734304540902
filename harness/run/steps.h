// How each sandboxed step of a run is set up: the paths it sees, what it may write, its
// environment; and the one line the host writes to a runner's control pipe.
#pragma once

#include <string>

#include "run.h"
#include "sandbox/sandbox.h"

namespace glgrade::run {

inline constexpr size_t kProgramOutputCap = 64 << 10;
inline constexpr size_t kResultsCap = 512ull << 20;

// The paths every step uses, as the step sees them.
struct View {
  std::string box, runtime, include, vrml;
};

View view_for(const sandbox::Policy& p, const std::string& work, const Install& in);

// What the step may write: the compile writes student.so into build/, the run writes nothing
// of the work folder. Writable space is otherwise the box's own size-limited tmpfs (/tmp, with
// HOME in it), so a program filling the disk fills only that.
enum class Writes { build_folder, nothing };

sandbox::Spec base_spec(const View& v, const std::string& work, const Install& in, Writes w,
                        const sandbox::Policy& p);

// The runner's (or VRML renderer's) step: cwd src/, stdout, stderr and the results channel;
// llvmpipe's shader cache as `shaders` says (sandbox::ShaderCache).
sandbox::Spec runner_spec(const View& v, const std::string& work, const Install& in,
                          const sandbox::Policy& p, const sandbox::Limits& limits,
                          const sandbox::ShaderCache& shaders);

// Writes `line` to the step's stdin and closes it (through the Process, which would otherwise
// close the number again later: in a threaded host, another run's pipe by then). The runner may
// already be gone (it crashed at start-up, or a limit killed it): the write must not raise
// SIGPIPE in the host, and the runner's result then says what happened.
void send_line(sandbox::Process& to, const std::string& line);

}  // namespace glgrade::run
