// `glgrade compare`: runs glgrade-compare (harness/compare/cli.cpp), which parses its own
// arguments with CLI11 and answers --help; linking its OpenCV and OpenImageIO here would cost
// every `glgrade run` most of a second of start-up.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "commands.h"

namespace glgrade::cli {

namespace {

int exec_compare(const std::vector<std::string>& args) {
  const char* env = std::getenv("GLGRADE_COMPARE_BIN");
  const char* bin = env && *env ? env : GLGRADE_COMPARE_BIN;
  std::vector<char*> argv = {const_cast<char*>("compare")};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(bin, argv.data());
  std::fprintf(stderr, "glgrade compare: cannot run %s: %s\n", bin, std::strerror(errno));
  return kExitGraderFault;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "compare",
      "Compare two frames: glgrade compare REF.png SUB.png [--settings S.json] [--out DIR]; "
      "prints the result as JSON (glgrade compare --help)");
  // Everything, --help included, goes to glgrade-compare as it was written.
  sub->prefix_command();
  sub->set_help_flag();
  return {sub, [sub] { return exec_compare(sub->remaining()); }};
}

}  // namespace glgrade::cli
