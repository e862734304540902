#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "commands.h"

namespace glgrade::cli {

int compare_command(int argc, char** argv) {
  const char* env = std::getenv("GLGRADE_COMPARE_BIN");
  const char* bin = env && *env ? env : GLGRADE_COMPARE_BIN;
  std::vector<char*> args = {const_cast<char*>("compare")};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  ::execv(bin, args.data());
  std::fprintf(stderr, "glgrade compare: cannot run %s: %s\n", bin, std::strerror(errno));
  return 3;
}

}  // namespace glgrade::cli
