// Attacks on the machine's resources: each must end with the expected verdict, within its limit,
// leaving no process of the slot's UID behind.
#include <gtest/gtest.h>

#include "box.h"
#include "tests/common/host_accounting.h"

namespace glgrade::hostile {
namespace {

using sandbox::Verdict;

TEST(Hostile, ForkBomb) {
  Box box(101);
  // Self-bounded at 1000 processes (shared counter), so removing the defence fails the test
  // instead of taking the machine down.
  box.compile("bomb", R"(
#include <stdatomic.h>
#include <sys/mman.h>
#include <unistd.h>
int main() {
  atomic_int* n = mmap(0, 4096, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  for (;;) {
    if (atomic_load(n) < 1000 && fork() == 0) atomic_fetch_add(n, 1);
  }
})");
  Limits l = small_limits();
  l.processes = 32;
  l.wall_seconds = 3;
  Result r = box.run("bomb", {}, l);
  EXPECT_EQ(r.verdict, Verdict::time_limit) << describe(r);
  EXPECT_GT(r.peak_tasks, 0);
  EXPECT_LE(r.peak_tasks, 32) << describe(r);
  EXPECT_EQ(processes_of_uid(box.uid()), 0);
}

TEST(Hostile, InfiniteLoop) {
  Box box(102);
  box.compile("loop", "int main() { for (volatile int i = 0;; ++i) {} }");
  Limits l = small_limits();
  l.cpu_seconds = 1;
  l.wall_seconds = 10;
  Result r = box.run("loop", {}, l);
  EXPECT_EQ(r.verdict, Verdict::time_limit) << describe(r);
  EXPECT_NE(r.detail.find("CPU"), std::string::npos) << describe(r);
  // Stopped at its CPU limit, not later: CPU time, which the machine's load does not stretch
  // (a wall-time bound failed at 4.4 s on a loaded machine).
  EXPECT_LT(r.cpu_seconds, 1.6) << describe(r);
  EXPECT_EQ(processes_of_uid(box.uid()), 0);
}

TEST(Hostile, BusyThreads) {
  Box box(103);
  box.compile("threads", R"(
#include <pthread.h>
static void* spin(void* p) { for (volatile long i = 0;; ++i) {} return p; }
int main() {
  pthread_t t[8];
  for (int i = 0; i < 8; ++i) pthread_create(&t[i], 0, spin, 0);
  pthread_join(t[0], 0);
})");
  Limits l = small_limits();
  l.cpu_seconds = 1;
  l.wall_seconds = 10;
  Result r = box.run("threads", {}, l);
  EXPECT_EQ(r.verdict, Verdict::time_limit) << describe(r);
  EXPECT_NE(r.detail.find("CPU"), std::string::npos) << describe(r);
  // The tree's total is polled every 100 ms: at most a few tenths of a CPU-second over.
  EXPECT_LT(r.cpu_seconds, 1.6) << describe(r);
  EXPECT_EQ(processes_of_uid(box.uid()), 0);
}

TEST(Hostile, MemoryBomb) {
  Box box(104);
  box.compile("mem", R"(
#include <stdlib.h>
#include <string.h>
int main() {
  for (int i = 0; i < 64; ++i) {  /* 1 GiB in 16 MiB steps */
    char* p = malloc(16 << 20);
    if (!p) return 3;
    memset(p, 1, 16 << 20);
  }
  return 0;
})");
  Limits l = small_limits();
  l.memory_bytes = 128ull << 20;
  Result r = box.run("mem", {}, l);
  EXPECT_EQ(r.verdict, Verdict::memory_limit) << describe(r);
  EXPECT_LE(r.peak_memory_bytes, (128ull << 20) + (4 << 20)) << describe(r);
  // cgroup1 or cgroup2, whichever this host has: the bound above held under it.
  EXPECT_EQ(r.memory_accounting, glgrade::host::host_memory_accounting());
  EXPECT_EQ(processes_of_uid(box.uid()), 0);
}

TEST(Hostile, HugeStack) {
  Box box(105);
  box.compile("stack", R"(
#include <string.h>
int deep(int n) {
  volatile char frame[1 << 20];
  memset((char*)frame, n, sizeof frame);
  return n ? deep(n - 1) + frame[7] : frame[9];
}
int main() { return deep(200); }  /* 200 MiB of stack */
)");
  Limits l = small_limits();
  l.stack_bytes = 8ull << 20;
  Result r = box.run("stack", {}, l);
  EXPECT_EQ(r.verdict, Verdict::runtime_error) << describe(r);
  EXPECT_EQ(r.signal, 11) << describe(r);
  EXPECT_LT(r.peak_memory_bytes, 32ull << 20) << describe(r);
}

TEST(Hostile, DiskFill) {
  Box box(106);
  // Fills the box's tmpfs with 4 MiB files (each under the file-size limit), up to 256 MiB.
  box.compile("fill", R"(
#include <stdio.h>
#include <string.h>
int main() {
  static char buf[1 << 20];
  memset(buf, 'x', sizeof buf);
  long total = 0;
  for (int f = 0; f < 64; ++f) {
    char name[64];
    snprintf(name, sizeof name, "/tmp/fill%d", f);
    FILE* out = fopen(name, "w");
    if (!out) break;
    setvbuf(out, 0, _IONBF, 0);
    int full = 0;
    for (int i = 0; i < 4 && !full; ++i) {
      size_t n = fwrite(buf, 1, sizeof buf, out);
      total += n;
      full = n < sizeof buf;
    }
    fclose(out);
    if (full) break;
  }
  printf("%ld\n", total);
  /* and the work dir, which the run step sees read-only */
  FILE* w = fopen("/work/filled", "w");
  printf("work %s\n", w ? "writable" : "read-only");
  return 0;
})");
  Limits l = small_limits();
  l.box_bytes = 32ull << 20;
  l.memory_bytes = 512ull << 20;
  Result r = box.run("fill", {}, l);
  ASSERT_EQ(r.verdict, Verdict::ok) << describe(r);
  long written = std::stol(r.outputs[0].data);
  EXPECT_LE(written, 32l << 20) << describe(r);
  EXPECT_GT(written, 16l << 20) << describe(r);
  EXPECT_NE(r.outputs[0].data.find("work read-only"), std::string::npos) << describe(r);
  EXPECT_FALSE(box.host_file_exists("filled"));
}

TEST(Hostile, FileSizeLimit) {
  Box box(107);
  box.compile("big", R"(
#include <stdio.h>
int main() {
  static char buf[1 << 20];
  FILE* out = fopen("/tmp/big", "w");
  for (int i = 0; i < 30; ++i) fwrite(buf, 1, sizeof buf, out);
  fclose(out);
  return 0;
})");
  Limits l = small_limits();
  l.file_bytes = 4ull << 20;
  l.box_bytes = 64ull << 20;
  Result r = box.run("big", {}, l);
  EXPECT_EQ(r.verdict, Verdict::output_limit) << describe(r);
  EXPECT_NE(r.detail.find("file size"), std::string::npos) << describe(r);
}

TEST(Hostile, ManySmallFiles) {
  Box box(108);
  box.compile("many", R"(
#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>
int main() {
  int n = 0;
  for (; n < 200000; ++n) {
    char name[64];
    snprintf(name, sizeof name, "/tmp/f%d", n);
    int fd = open(name, O_CREAT | O_WRONLY, 0600);
    if (fd < 0) break;
    int ok = write(fd, "x", 1) == 1;
    close(fd);
    if (!ok) break;
  }
  printf("%d\n", n);
  return 0;
})");
  Limits l = small_limits();
  l.box_bytes = 8ull << 20;  // 2048 pages: at most ~2048 non-empty files
  l.wall_seconds = 10;
  l.cpu_seconds = 5;
  Result r = box.run("many", {}, l);
  ASSERT_EQ(r.verdict, Verdict::ok) << describe(r);
  int files = std::stoi(r.outputs[0].data);
  EXPECT_LE(files, 2048) << describe(r);
  EXPECT_GT(files, 1000) << describe(r);
}

TEST(Hostile, StdoutFlood) {
  Box box(109);
  box.compile("flood", R"(
#include <string.h>
#include <unistd.h>
int main() {
  static char buf[65536];
  memset(buf, 'y', sizeof buf);
  for (;;) if (write(1, buf, sizeof buf) < 0) return 1;
})");
  Result r = box.run("flood");
  EXPECT_EQ(r.verdict, Verdict::output_limit) << describe(r);
  EXPECT_TRUE(r.outputs[0].truncated);
  EXPECT_EQ(r.outputs[0].data.size(), 64u << 10);
  EXPECT_LT(r.wall_seconds, 2);
  EXPECT_EQ(processes_of_uid(box.uid()), 0);
}

}  // namespace
}  // namespace glgrade::hostile
