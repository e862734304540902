// Helpers for the hostile tests: a host work directory for one slot, C programs compiled by the
// box's own gcc (so the compiler runs sandboxed too), runs under small limits, and the checks
// that nothing escaped (no process of the slot's UID left behind).
#pragma once

#include <string>
#include <vector>

#include "sandbox/sandbox.h"

namespace glgrade::hostile {

using sandbox::Limits;
using sandbox::Result;

// Tight limits for attacks: small enough that each test takes seconds.
Limits small_limits();

class Box {
 public:
  explicit Box(int slot);  // each test uses its own slot, so leftovers are attributable
  ~Box();
  Box(const Box&) = delete;
  Box& operator=(const Box&) = delete;

  const std::string& host_dir() const { return dir_; }
  int slot() const { return slot_; }
  unsigned uid() const;

  void write(const std::string& name, const std::string& content) const;
  bool host_file_exists(const std::string& name) const;

  // gcc -O1 -pthread NAME.c -o NAME inside the box (work dir bound writable at /work).
  // Fails the current test (ADD_FAILURE) if the compile is not ok.
  void compile(const std::string& name, const std::string& source) const;
  // The raw compile of a source file, for compile-time attacks.
  Result compile_raw(const std::string& file, const std::vector<std::string>& extra_args,
                     const Limits& limits) const;

  // Runs /work/NAME ARGS... sandboxed, work dir read-only at /work.
  Result run(const std::string& name, const std::vector<std::string>& args = {},
             const Limits& limits = small_limits(), bool work_writable = false) const;

 private:
  int slot_;
  std::string dir_;
};

// Processes (threads excluded) whose real UID is uid.
int processes_of_uid(unsigned uid);

std::string describe(const Result& r);

}  // namespace glgrade::hostile
