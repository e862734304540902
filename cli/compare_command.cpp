// Subcommands done by another binary of glgrade's, which parses its own arguments with CLI11 and
// answers --help: `glgrade compare` (glgrade-compare) and `glgrade grade|check|bless|
// assignments` (glgrade-grader). Linking their OpenCV here would cost every `glgrade run` its
// start-up time.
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

// Replaces this process with `bin` ($env_name overrides the built one), argv[0] = `argv0`.
int exec_binary(const char* env_name, const char* built, const std::vector<std::string>& head,
                const std::vector<std::string>& args) {
  const char* env = std::getenv(env_name);
  const char* bin = env && *env ? env : built;
  std::vector<char*> argv;
  for (const std::string& a : head) argv.push_back(const_cast<char*>(a.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(bin, argv.data());
  std::fprintf(stderr, "glgrade %s: cannot run %s: %s\n", head.back().c_str(), bin,
               std::strerror(errno));
  return kExitGraderFault;
}

// A subcommand whose every argument, --help included, goes to the other binary as written.
CLI::App* pass_through(CLI::App& app, const char* name, const char* help) {
  CLI::App* sub = app.add_subcommand(name, help);
  sub->prefix_command();
  sub->set_help_flag();
  return sub;
}

Command grader(CLI::App& app, const char* name, const char* help) {
  CLI::App* sub = pass_through(app, name, help);
  const std::string n = name;
  return {sub, [sub, n] {
            return exec_binary("GLGRADE_GRADER_BIN", GLGRADE_GRADER_BIN, {"glgrade-grader", n},
                               sub->remaining());
          }};
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  CLI::App* sub = pass_through(
      app, "compare",
      "Compare two frames: glgrade compare REF.png SUB.png [--settings S.json] [--out DIR]; "
      "prints the result as JSON (glgrade compare --help)");
  return {sub, [sub] {
            return exec_binary("GLGRADE_COMPARE_BIN", GLGRADE_COMPARE_BIN, {"compare"},
                               sub->remaining());
          }};
}

Command add_assignments_command(CLI::App& app) {
  return grader(app, "assignments",
                "List every assignment id with its title (glgrade assignments --help)");
}

Command add_grade_command(CLI::App& app) {
  return grader(app, "grade",
                "Grade a submission: glgrade grade -a ID FILE... [--out DIR] [--lang ro|en] "
                "[--format gradescope] (glgrade grade --help)");
}

Command add_check_command(CLI::App& app) {
  return grader(app, "check",
                "Check assignments: references, golden frames, variants (glgrade check --help)");
}

Command add_bless_command(CLI::App& app) {
  return grader(app, "bless",
                "Rewrite assignments' golden frame hashes after looking at the frames "
                "(glgrade bless --help)");
}

}  // namespace glgrade::cli
