// The system-call filter every sandboxed step runs under (loaded by bubblewrap just before it
// executes the step, so bubblewrap itself can still set up namespaces and mounts).
//
// Default allow, with a deny list of what a lab program, a compiler and llvmpipe never need and an
// attacker does: a denied call kills the process with SIGSYS, which the verdict reports as a
// security violation. clone3 answers ENOSYS instead (its flags live in memory the filter cannot
// inspect; glibc then falls back to clone, whose flags are checked).
#pragma once

#include <string>
#include <vector>

namespace glgrade::sandbox {

// The compiled BPF program (cached; built on first use). Empty with *error set on failure.
const std::vector<unsigned char>& seccomp_program(std::string* error);

// A sealed memfd holding the program, positioned at 0, for bwrap --seccomp. -1 with *error.
int seccomp_program_fd(std::string* error);

// Names of the denied calls, for the documentation test and docs/sandbox.md.
std::vector<std::string> seccomp_denied_calls();

}  // namespace glgrade::sandbox
