#pragma once
namespace glgrade::cli {
// argv[0] is the subcommand's name. Exit status: 0 done, 2 bad usage or input, 3 grader fault.
int run_command(int argc, char** argv);
int compare_command(int argc, char** argv);
// grade, check, bless, assignments: glgrade-grader (cli/grade_commands.cpp) does them.
int grader_command(int argc, char** argv);
// serve, worker, admin: glgrade-server (server/main.cpp) does them.
int server_command(int argc, char** argv);
}  // namespace glgrade::cli
