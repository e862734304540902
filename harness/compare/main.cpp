// Standalone `glgrade-compare`, the same command as `glgrade compare`.
#include "harness/compare/cli.h"

int main(int argc, char** argv) {
  return glgrade::compare::cli_main(argc, argv);
}
