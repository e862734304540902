// `glgrade compare REF.png SUB.png [--settings S.json] [--out DIR]`: prints the result as JSON
// on stdout. Returns 0 whatever the status, 2 on bad input (message on stderr).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace glgrade::compare {

// argv[0] is the subcommand name ("compare").
int cli_main(int argc, char** argv);

// Same, with explicit streams (args excludes argv[0]); used by the tests.
int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace glgrade::compare
