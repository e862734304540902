// Work folders carry their host's pid and pid namespace; what a host killed with SIGKILL left
// (its warm runners' folders, a submission being run) is removed by the next process that makes
// one, and nothing else is.
#include <gtest/gtest.h>
#include <dirent.h>
#include <fcntl.h>
#include <grp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "run/staging.h"
#include "sandbox/access.h"
#include "sandbox/chain.h"
#include "sandbox/namespaces.h"

namespace glgrade::testing {
namespace {
namespace fs = std::filesystem;

// A pid that has exited (and been reaped).
pid_t gone_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) _exit(0);
  int st = 0;
  ::waitpid(pid, &st, 0);
  return pid;
}

TEST(WorkDirs, AreNamedAfterTheirHost) {
  const fs::path made = run::make_work_dir();
  EXPECT_EQ(made.filename().string().rfind("glgrade-" + std::to_string(::getpid()) + "-" +
                                               sandbox::own_pid_namespace() + "-",
                                           0),
            0u)
      << made;
  EXPECT_TRUE(fs::is_directory(made / "src"));
  std::error_code ec;
  fs::remove_all(made, ec);
}

TEST(WorkDirs, WhatAGoneHostLeftIsRemovedAndNothingElse) {
  const fs::path tmp = fs::temp_directory_path() / ("glgrade-workdirs-" + std::to_string(::getpid()));
  fs::create_directories(tmp / "elsewhere");
  const std::string ns = sandbox::own_pid_namespace();
  const std::string dead = std::to_string(gone_pid()), alive = std::to_string(::getpid());
  const std::vector<std::string> removed = {"glgrade-" + dead + "-" + ns + "-a1B2c3"};
  const std::vector<std::string> kept = {
      "glgrade-" + alive + "-" + ns + "-a1B2c3",  // a live host's
      "glgrade-" + dead + "-12345-a1B2c3",        // another namespace's: its pid means nothing here
      "glgrade-a1B2c3",                           // an older name without a host
      "glgrade-" + dead + "-" + ns + "-a1B2c3-x",  // not the pattern
      "glgrade-" + dead + "-" + ns + "-a1B2"};
  for (const auto& names : {removed, kept})
    for (const std::string& n : names) {
      fs::create_directories(tmp / n / "src");
      std::ofstream(tmp / n / "src" / "patrat.c") << "int main(void) { return 0; }\n";
    }
  // A link named as a gone host's folder: the link may go, never what it points to.
  const std::string link = "glgrade-" + dead + "-" + ns + "-l1nk00";
  std::ofstream(tmp / "elsewhere" / "keep.c") << "kept\n";
  fs::create_directory_symlink(tmp / "elsewhere", tmp / link);

  run::sweep_work_dirs_of_gone_hosts(tmp.string());
  for (const std::string& n : removed) EXPECT_FALSE(fs::exists(tmp / n)) << n;
  for (const std::string& n : kept) EXPECT_TRUE(fs::exists(tmp / n / "src" / "patrat.c")) << n;
  EXPECT_TRUE(fs::exists(tmp / "elsewhere" / "keep.c"));
  std::error_code ec;
  fs::remove_all(tmp, ec);
}


// What `uid` can do with `path` from a child process switched to it: 0 when it could open the
// path for reading (and list it, for a folder), else the errno.
int open_as(uid_t uid, const fs::path& path) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::setgroups(0, nullptr) != 0 || ::setresgid(uid, uid, uid) != 0 ||
        ::setresuid(uid, uid, uid) != 0)
      _exit(200);
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) _exit(errno);
    if (fs::is_directory(path) && ::opendir(path.c_str()) == nullptr) _exit(errno);
    _exit(0);
  }
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 255;
}

// Another account of the grading host (a student with a shell on it) must neither read a
// submission being graded nor plant a header beside it; the box's own UID must still get in.
TEST(WorkDirs, AreClosedToOtherUsersOfTheHostAndOpenToTheBoxGivenThem) {
  if (::geteuid() != 0) GTEST_SKIP() << "switching to other UIDs needs root";
  const fs::path made = run::make_work_dir();
  if (!sandbox::keeps_acls(made.string())) GTEST_SKIP() << "TMPDIR keeps no ACLs";
  std::ofstream(made / "src" / "patrat.c") << "int main(void) { return 0; }\n";
  const uid_t stranger = 65534, box = sandbox::kSlotUidBase + 7;
  EXPECT_EQ(open_as(stranger, made), EACCES);
  EXPECT_EQ(open_as(stranger, made / "src" / "patrat.c"), EACCES);
  EXPECT_EQ(open_as(box, made / "src" / "patrat.c"), EACCES);
  ASSERT_EQ(sandbox::open_to_uid(made.string(), box, false), "");
  EXPECT_EQ(open_as(box, made), 0);
  EXPECT_EQ(open_as(box, made / "src" / "patrat.c"), 0);
  EXPECT_EQ(open_as(stranger, made / "src" / "patrat.c"), EACCES);
  // A second grant for another box keeps the first.
  ASSERT_EQ(sandbox::open_to_uid(made.string(), box + 1, false), "");
  EXPECT_EQ(open_as(box, made / "src" / "patrat.c"), 0);
  EXPECT_EQ(open_as(box + 1, made / "src" / "patrat.c"), 0);
  std::error_code ec;
  fs::remove_all(made, ec);
}

}  // namespace
}  // namespace glgrade::testing
