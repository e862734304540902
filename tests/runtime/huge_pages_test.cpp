// A lab run's large allocations come in transparent huge pages when the host offers them
// (GLIBC_TUNABLES=glibc.malloc.hugetlb=1 in the runner's environment, and the THP settings of
// /sys visible in the box, where glibc reads them): each page fault costs microseconds in a
// virtual machine, and llvmpipe's buffers took thousands of them per run.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "harness.h"

namespace glgrade::testing {
namespace {

// The host's THP mode ("always", "madvise" or "never"), "" when the kernel has none.
std::string host_thp_mode() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(f, line);
  const size_t a = line.find('['), b = line.find(']');
  return a == std::string::npos || b == std::string::npos ? "" : line.substr(a + 1, b - a - 1);
}

// Touches a 16 MiB malloc block and prints the process's anonymous huge pages (kB).
const char* kProgram = R"(
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
int main(void) {
  char line[256];
  long kb = -1;
  char* p = malloc(16 << 20);
  memset(p, 1, 16 << 20);
  FILE* f = fopen("/proc/self/smaps_rollup", "r");
  while (f && fgets(line, sizeof line, f))
    if (sscanf(line, "AnonHugePages: %ld kB", &kb) == 1) break;
  printf("huge %ld\n", kb);
  return p[12345] == 1 ? 0 : 1;
}
)";

TEST(RunnerMemory, LargeBlocksComeInHugePagesWhenTheHostOffersThem) {
  const std::string mode = host_thp_mode();
  if (mode != "always" && mode != "madvise") GTEST_SKIP() << "THP is '" << mode << "' here";
  RunOut r = run({{{"big.c", kProgram}}, nullptr, /*sandboxed=*/true});
  ASSERT_EQ(r.run["verdict"], "ok") << r.run.dump(2);
  long kb = -1;
  ASSERT_EQ(std::sscanf(r.run.value("stdout", "").c_str(), "huge %ld", &kb), 1) << r.run.dump(2);
  EXPECT_GE(kb, 2048) << "no huge page for a 16 MiB block: " << r.run.value("stdout", "");
}

}  // namespace
}  // namespace glgrade::testing
