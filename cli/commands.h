// The subcommands of `glgrade`, each in its own file, all parsed by one CLI11 App (main.cpp).
//
// Adding a subcommand: write `Command add_NAME_command(CLI::App& app)` in cli/NAME_command.cpp.
// It calls app.add_subcommand("NAME", "one line for --help"), declares its options and
// positionals on that subcommand (typed, with CLI11 validators: CLI::IsMember, CLI::Range,
// CLI::ExistingFile... rather than checks of its own), binding them to a struct it owns through
// a std::shared_ptr, and returns {subcommand, action}: the action runs after a successful parse,
// reads the struct and returns the exit status. Then list add_NAME_command in kCommands in
// main.cpp. Nested families (`glgrade pool serve|stop|status`) add subcommands to their own
// subcommand the same way. `--help` on every level, `--opt=value` and `--opt value`, and the
// usage errors (exit 2, message on stderr) come from CLI11 for all of them alike.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace glgrade::cli {

// Exit status of every subcommand: 0 done, 2 bad usage or input, 3 a fault of the grader.
inline constexpr int kExitOk = 0, kExitBadInput = 2, kExitGraderFault = 3;

struct Command {
  CLI::App* app;             // the subcommand, owned by the parent App
  std::function<int()> run;  // called when this subcommand was the one given
};

Command add_run_command(CLI::App& app);
// Done by glgrade-compare / glgrade-grader (compare_command.cpp), which parse their arguments.
Command add_compare_command(CLI::App& app);
Command add_assignments_command(CLI::App& app);
Command add_grade_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_bless_command(CLI::App& app);

}  // namespace glgrade::cli
