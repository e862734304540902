// A served box's server (sandbox/served.h, docs/sandbox.md "Served boxes"): glgrade-runner
// --serve and glgrade-vrml --serve, each after loading its libraries and before any GL state.
#pragma once

#include <string>

namespace glgrade {

// Serves request lines from fd 0 until EOF (then exits): each in a forked child, reported on
// fd 4 once the box is clean again. Returns only in a child, with its request line. Before the
// first request it initialises LLVM's X86 target and trims its heap, which every child shares.
std::string serve_runs();

}  // namespace glgrade
