// A step that may write (the compile step writes its output into the host work directory) plants
// things for the host to follow; the host's reader must refuse each of them.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "box.h"
#include "sandbox/safe_read.h"

namespace glgrade::hostile {
namespace {

using sandbox::Verdict;

TEST(Hostile, SymlinkPlantedForTheHost) {
  Box box(140);
  box.compile("plant", R"(
#include <sys/stat.h>
#include <unistd.h>
int main() {
  mkdir("/work/sub", 0755);
  int a = symlink("/etc/shadow", "/work/result.json");
  int b = symlink("/etc", "/work/sub/link");
  int c = mkfifo("/work/fifo.json", 0644);
  int d = link("/work/plant", "/work/hardlink.json");
  return a || b || c || d;
})");
  Result r = box.run("plant", {}, small_limits(), /*work_writable=*/true);
  ASSERT_EQ(r.verdict, Verdict::ok) << describe(r);
  std::string err;
  int dir = sandbox::open_directory_nofollow(box.host_dir(), &err);
  ASSERT_GE(dir, 0) << err;
  for (const char* name : {"result.json", "sub/link/shadow", "sub/link/passwd", "fifo.json",
                           "hardlink.json", "../../etc/passwd"}) {
    err.clear();
    auto data = sandbox::read_regular_file_nofollow(dir, name, 1 << 20, &err);
    EXPECT_FALSE(data.has_value()) << name << " was followed: " << data->substr(0, 40);
    EXPECT_FALSE(err.empty()) << name;
  }
  ::close(dir);
}

// The other side: a genuine result file is read.
TEST(Hostile, GenuineResultFileIsRead) {
  Box box(141);
  box.compile("honest", R"(
#include <stdio.h>
int main() { FILE* f = fopen("/work/out.txt", "w"); fputs("42\n", f); return fclose(f); })");
  Result r = box.run("honest", {}, small_limits(), /*work_writable=*/true);
  ASSERT_EQ(r.verdict, Verdict::ok) << describe(r);
  std::string err;
  int dir = sandbox::open_directory_nofollow(box.host_dir(), &err);
  auto data = sandbox::read_regular_file_nofollow(dir, "out.txt", 1 << 20, &err);
  ASSERT_TRUE(data.has_value()) << err;
  EXPECT_EQ(*data, "42\n");
  EXPECT_FALSE(sandbox::read_regular_file_nofollow(dir, "out.txt", 2, &err).has_value());
  ::close(dir);
}

}  // namespace
}  // namespace glgrade::hostile
