// Builds a "student" shared object the way the build stage does (lld, the wrap response file),
// so tests exercise the real linking scheme rather than calling __wrap_* by hand.
#pragma once

#include <string>
#include <vector>

namespace glgrade::trace::testing {

struct StudentSo {
  std::string path;  // empty when the compile failed
  std::string log;   // compiler output
};

// Compiles `c_source` into a .so in a fresh temporary directory. `wrap` adds -Wl,@<rsp>.
StudentSo compile_student_so(const std::string& c_source, bool wrap,
                             const std::vector<std::string>& extra_flags = {});

// Runs `command` through the shell, returning its exit status and appending stdout+stderr.
int run_command(const std::string& command, std::string* output);

}  // namespace glgrade::trace::testing
