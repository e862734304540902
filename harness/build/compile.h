// Compiling and linking a submission into student.so, one sandboxed step; and which compiler a
// submission gets.
//
// Two compilers build a submission. C sources go to tcc inside the runner itself (libtcc,
// harness/runtime/runner/load_tcc.cpp): no compile box, no linker, ~15 ms against ~100 ms for
// gcc + ld, and the same frames (tests/labs checks every reference program both ways). gcc/g++
// build C++, anything tcc refuses (its diagnostics are then gcc's, which students read better),
// and whatever an instructor forces to gcc.
//
// All GL, GLU and aux calls of the student's objects are redirected (ld --wrap) to counting
// wrappers in libglgrade_runtime.so, so the link needs nothing but that library and libc/libm,
// and GNU ld does it fastest (34 ms here; gold 41 ms; lld 79 ms, most of it loading libLLVM).
// A precompiled prefix header (windows.h, GL, GLU, GLAUX and the C headers Visual C made
// visible) keeps the compile at the cost of compiling against the plain system GL headers.
#pragma once

#include <string>
#include <vector>

#include "sandbox/sandbox.h"

namespace glgrade::build {

// Where the toolchain's parts are, as the compile step sees them (host paths when unsandboxed,
// box paths inside the sandbox).
struct Toolchain {
  std::string include_dir;  // harness/include: the headers students include
  std::string pch_dir;      // holds glgrade_prefix.h and glgrade_prefix.h.gch/{c,c++}
  std::string runtime_dir;  // libglgrade_runtime.so and wrap.rsp
};

struct Request {
  std::string src_dir;               // the submission (cwd of the compiler), as the step sees it
  std::vector<std::string> sources;  // file names inside src_dir
  std::string output;                // the shared object to write, as the step sees it
  std::string renames;               // renames_header (renames.h), as the step sees it; "" if none
};

enum class Compiler { automatic, gcc, tcc };
Compiler compiler_from_string(
    const std::string& s);  // "auto" | "gcc" | "tcc"; throws invalid_argument
const char* to_string(Compiler c);

// Why tcc must not build the submission with this code file (source or header) ("" if it may):
// it is C++, or it mentions a constructor or destructor attribute, which tcc's in-memory output
// would never run.
std::string tcc_unsuitable(const std::string& name, const std::string& text);

std::string extension(const std::string& name);  // lower-case, without the dot
bool is_source(const std::string& name);         // .c .cpp .cc .cxx (case-insensitive)
bool is_cxx(const std::string& name);

// The compiler command line (pure: tested without running it).
std::vector<std::string> command(const Request& r, const Toolchain& t);

struct Outcome {
  bool ok = false;
  std::string diagnostics;  // the compiler's and linker's messages, capped
  bool diagnostics_truncated = false;
  sandbox::Result step;
};

// Runs the compile under `policy` with the given limits and environment.
Outcome compile(const Request& r, const Toolchain& t, const sandbox::Spec& base,
                const sandbox::Policy& policy);

}  // namespace glgrade::build
