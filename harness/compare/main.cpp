// Standalone `glgrade-compare`, the same command as `glgrade compare` (which runs this binary).
#include <malloc.h>

#include "harness/compare/cli.h"

int main(int argc, char** argv) {
  // Keep freed memory in the heap: the comparison allocates and frees frame-sized buffers, and
  // with glibc's default thresholds each is unmapped or trimmed and faults back in on the next
  // use (~10 us a page on a VM), which cost an 800x600 comparison 2-3x its CPU time.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  return glgrade::compare::cli_main(argc, argv);
}
