// How the student's code gets into the runner: two sibling loaders with the same result.
//   load_so.cpp   dlopen of the shared object gcc/g++ built in the compile box
//   load_tcc.cpp  libtcc compiles C sources into this process's memory (no compile box, no
//                 linker: milliseconds instead of the ~100 ms of gcc + ld)
// Either way the entry points are found the same way and nothing of the student's runs yet.
#pragma once

#include <GL/glaux.h>

#include <string>
#include <vector>

namespace glgrade::runner {

using MainFn = int (*)(int, char**, char**);
using WinMainFn = int (*)(HINSTANCE, HINSTANCE, LPSTR, int);

struct Program {
  MainFn main = nullptr;
  WinMainFn win_main = nullptr;
};

struct Loaded {
  bool ok = false;
  std::string error;  // why not: a dlopen message, or the compiler's diagnostics
  Program program;
};

// dlopen(path) with RTLD_NOW: constructors of the student's code run here.
Loaded load_shared_object(const std::string& path);

struct TccRequest {
  std::vector<std::string> sources;  // relative to the working directory
  std::vector<std::string> include_dirs;
  std::string wrap_list;             // the ld response file of --wrap=NAME lines (runtime/wrap.rsp)
  std::vector<std::string> renames;  // the submission's own names to rename (build/renames.h)
  std::string prefix;                // tcc_prefix_of: the prefix header tcc includes
};

// The flattened prefix header beside the runner (runtime/tcc/glgrade_prefix.h, made by
// build/flatten_prefix.py), or "" when it is not there: tcc then includes <glgrade_prefix.h>.
std::string tcc_prefix_of(const char* runner_path);

// A pooled runner compiles the prefix header once while it waits: the first compile in a
// process pays for tcc's own pages and the headers' (~13 ms against ~5 ms after).
void warm_up_tcc(const std::vector<std::string>& include_dirs, const std::string& prefix);

// Compiles and relocates in memory. Symbols the wrap list names resolve to the runtime's
// __wrap_NAME, as ld --wrap makes them for the gcc build, unless the program defines them.
Loaded compile_with_tcc(const TccRequest& r);

}  // namespace glgrade::runner
