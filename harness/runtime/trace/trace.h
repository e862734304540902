// What the student's code called, and the GL state it left: the evidence rubrics check beyond
// pixels ("uses gluSphere", "enables GL_LIGHT0", "draws with GL_QUAD_STRIP").
//
// The student's shared object is linked with the response file GLGRADE_WRAP_RSP, so its calls go
// to __wrap_* functions that count and forward. Only the student's own calls are counted: the
// runtime's and GLU's internal GL calls bypass the wrappers.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace glgrade::trace {

// {"auxSolidTeapot": 1, "glBegin": 12, ...}: functions called at least once, sorted by name. The
// aux A/W variants are reported under the name students write (auxInitWindowA -> auxInitWindow).
nlohmann::json calls_json();

// {"GL_QUADS": 3, ...}: primitive modes passed to glBegin; a mode GL does not know is reported
// as its hexadecimal value ("0x000A").
nlohmann::json begin_modes_json();

// {"GL_DEPTH_BUFFER_BIT": 3, ...}: how many glClear calls included each buffer bit.
nlohmann::json clear_bits_json();

// [{"call": "gluCylinder", "base": 35, "top": 35, "height": 50, "slices": 4, "stacks": 1,
// "count": 2}, ...]: each distinct GLU quadric call with its shape arguments (gluSphere: radius,
// slices, stacks; gluDisk: inner, outer, slices, loops; gluPartialDisk: also start, sweep), in
// the order first drawn, at most 64 of them.
nlohmann::json quadrics_json();

// {"calls": ..., "begin_modes": ..., "clear_bits": ..., "quadrics": ...} (and
// "quadrics_truncated": true past 64 distinct quadric calls): what the program called so far.
nlohmann::json summary_json();

// The fixed-function state labs care about, queried from the current context (one JSON object,
// keys sorted). It reads glGetError first and reports it as "error" — which clears GL's error
// flag — so call it where no later check of glGetError by the student's code is expected
// (e.g. when presenting a frame). With no current context it returns {"no_context": true};
// between glBegin and glEnd, where GL answers no query, {"inside_begin_end": true}.
// Light positions/spot directions and clip planes are in eye coordinates, as GL stores them;
// matrices are 16 floats in GL's column-major order (translation in elements 12-14).
nlohmann::json state_snapshot();

// Zeroes all counters (tests, or between runs in one process).
void reset();

// Names of the wrappers that the dynamic linker cannot find in this process (dlsym on
// "__wrap_<name>"). Non-empty means the runner was linked without exporting its symbols
// (-rdynamic / ENABLE_EXPORTS) or without glgrade_rt_trace_aux: the student's calls would then
// fail to resolve at dlopen time.
std::vector<std::string> unexported_wrappers();

}  // namespace glgrade::trace
