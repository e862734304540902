#pragma once
namespace glgrade::cli {
// argv[0] is the subcommand's name. Exit status: 0 done, 2 bad usage or input, 3 grader fault.
int run_command(int argc, char** argv);
int compare_command(int argc, char** argv);
}  // namespace glgrade::cli
