// glgrade: the command line. One CLI11 App; each subcommand registers itself (commands.h).
#include <cstdio>

#include "commands.h"
#include "pool_daemon.h"

namespace {

using glgrade::cli::Command;

// Every subcommand, in the order --help lists them.
Command (*const kCommands[])(CLI::App&) = {
    glgrade::cli::add_run_command,
    glgrade::cli::add_compare_command,
    glgrade::cli::pool::add_pool_command,
    glgrade::cli::add_assignments_command,
    glgrade::cli::add_grade_command,
    glgrade::cli::add_check_command,
    glgrade::cli::add_bless_command,
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "glgrade: compiles and runs OpenGL/GLAUX lab programs headlessly under an event script, "
      "compares their frames, and grades them by the course's rubrics.",
      "glgrade"};
  app.require_subcommand(1);
  app.fallthrough(false);
  std::vector<Command> commands;
  for (auto add : kCommands) commands.push_back(add(app));
  // CLI11 would only say "A subcommand is required" for `glgrade frobnicate`.
  if (argc > 1 && argv[1][0] != '-') {
    try {
      app.get_subcommand(argv[1]);
    } catch (const CLI::OptionNotFound&) {
      std::fprintf(stderr,
                   "glgrade: unknown command \"%s\"\nRun with --help for more information.\n",
                   argv[1]);
      return glgrade::cli::kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a ParseError too, whose status is 0; every real usage error is exit 2.
    return app.exit(e) == 0 ? glgrade::cli::kExitOk : glgrade::cli::kExitBadInput;
  }
  for (const Command& c : commands)
    if (c.app->parsed()) return c.run();
  return glgrade::cli::kExitBadInput;  // unreachable: require_subcommand(1)
}
