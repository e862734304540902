#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "commands.h"

namespace glgrade::cli {

namespace {
// Replaces this process with `bin`, giving it argv[0..argc) after `first` (its command word).
int exec_helper(const char* env_name, const char* built, const char* first, int argc,
                char** argv, int skip) {
  const char* env = std::getenv(env_name);
  const char* bin = env && *env ? env : built;
  std::vector<char*> args = {const_cast<char*>(first)};
  for (int i = skip; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  ::execv(bin, args.data());
  std::fprintf(stderr, "glgrade %s: cannot run %s: %s\n", argv[0], bin, std::strerror(errno));
  return 3;
}
}  // namespace

int compare_command(int argc, char** argv) {
  return exec_helper("GLGRADE_COMPARE_BIN", GLGRADE_COMPARE_BIN, "compare", argc, argv, 1);
}

int grader_command(int argc, char** argv) {
  // glgrade-grader's own argv[1] is the command (grade, check...), as ours.
  return exec_helper("GLGRADE_GRADER_BIN", GLGRADE_GRADER_BIN, "glgrade-grader", argc, argv, 0);
}

int server_command(int argc, char** argv) {
#ifdef GLGRADE_SERVER_BIN
  return exec_helper("GLGRADE_SERVER_BIN", GLGRADE_SERVER_BIN, "glgrade-server", argc, argv, 0);
#else
  std::fprintf(stderr, "glgrade %s: this build has no server (server/ was skipped)\n", argv[0]);
  return 3;
#endif
}

}  // namespace glgrade::cli
