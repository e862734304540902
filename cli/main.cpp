// glgrade: the command line. Each subcommand is a function of its stage.
#include <cstdio>
#include <cstring>
#include <string>

#include "commands.h"
#include "pool_daemon.h"

namespace {
void usage(FILE* f) {
  std::fputs(
      "usage:\n"
      "  glgrade run FILE... [--script S.json] [--out DIR] [--compiler auto|gcc|tcc]\n"
      "              [--no-pool] [--no-sandbox]\n"
      "      compile and run a lab program (or render a .wrl scene) under an event script;\n"
      "      writes DIR/NAME.png for each capture and DIR/run.json (default DIR: out)\n"
      "  glgrade pool serve|stop|status\n"
      "      the per-user daemon that keeps runners warm between runs (started by run)\n"
      "  glgrade compare REF.png SUB.png [--settings S.json] [--out DIR]\n"
      "      compare two frames; prints the result as JSON\n"
      "  glgrade assignments [--lang ro|en] [--json]\n"
      "      list every assignment id with its title\n"
      "  glgrade grade --assignment ID FILE... [--out DIR] [--lang ro|en] [--format gradescope]\n"
      "      grade a submission: DIR/grade.json, DIR/feedback.md, DIR/evidence/\n"
      "  glgrade check [ID...] [-j N]\n"
      "      check assignments: references, golden frames, variants (what CI runs)\n"
      "  glgrade bless ID...\n"
      "      rewrite the golden frame hashes of assignments after looking at the frames\n"
      "  glgrade serve [--listen HOST:PORT] [--data DIR] [--db postgresql://...] [--config FILE]\n"
      "      the grading service: HTTP API (docs/api.md), web pages, workers\n"
      "  glgrade worker --db postgresql://... [--workers N]\n"
      "      a grading worker of a service that shares its database\n"
      "  glgrade admin create-user|set-password|revoke-tokens|list-users|add-member ...\n"
      "      accounts, straight in the service's database\n",
      f);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  std::string cmd = argv[1];
  if (cmd == "run") return glgrade::cli::run_command(argc - 1, argv + 1);
  if (cmd == "compare") return glgrade::cli::compare_command(argc - 1, argv + 1);
  if (cmd == "pool") return glgrade::cli::pool::pool_command(argc - 1, argv + 1);
  if (cmd == "grade" || cmd == "check" || cmd == "bless" || cmd == "assignments")
    return glgrade::cli::grader_command(argc - 1, argv + 1);
  if (cmd == "serve" || cmd == "worker" || cmd == "admin")
    return glgrade::cli::server_command(argc - 1, argv + 1);
  std::fprintf(stderr, "glgrade: unknown command \"%s\"\n", cmd.c_str());
  usage(stderr);
  return 2;
}
