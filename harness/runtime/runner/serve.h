// The runner as a served box's server (sandbox/served.h, docs/sandbox.md "Served boxes").
#pragma once

#include <string>

namespace glgrade::runner {

// Serves request lines from fd 0 until EOF (then exits): each in a forked child, reported on
// fd 4 once the box is clean again. Returns only in a child, with its request line.
std::string serve_runs();

}  // namespace glgrade::runner
