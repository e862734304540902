#include "commands.h"
#include "compare/cli.h"

namespace glgrade::cli {
int compare_command(int argc, char** argv) { return glgrade::compare::cli_main(argc, argv); }
}  // namespace glgrade::cli
