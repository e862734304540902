// llvmpipe's shader cache between boxes (sandbox::ShaderCache): what a trusted reference run
// writes, a student's run finds and cannot change, and the frames are those of a run without it.
// Each program reports, after drawing, how much its own cache (the box's tmpfs) was given: Mesa
// writes there only the variants it had to compile, from a thread of its own, so the report
// waits up to 3 s (real time) for a write before it says there was none.
#include <gtest/gtest.h>
#include <sys/acl.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "harness.h"
#include "run/pool.h"
#include "run/shader_db.h"
#include "sandbox/access.h"
#include "sandbox/chain.h"
#include "sandbox/shader_cache.h"

namespace glgrade::testing {
namespace {
namespace fs = std::filesystem;
using Mode = sandbox::ShaderCache::Mode;

// Prints "scratch <bytes of the box's own cache>" and "db <what writing the shared one did>".
const char* kReport = R"(
#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>
static long foz_size(const char* root, char* found) {
  char p[512]; DIR* d = opendir(root); struct dirent* e; long n = -1;
  if (!d) return -1;
  while ((e = readdir(d))) {
    struct stat st;
    if (e->d_name[0] == '.') continue;
    snprintf(p, sizeof p, "%s/%s/llvmpipe/foz_cache.foz", root, e->d_name);
    if (stat(p, &st) == 0) { n = (long)st.st_size; if (found) snprintf(found, 512, "%s", p); }
  }
  closedir(d);
  return n;
}
static void report(void) {
  char db[512] = "";
  long scratch = foz_size("/tmp/mesa-shaders/mesa_shader_cache_sf", NULL);
  for (int i = 0; i < 150 && scratch >= 0 && scratch <= 16; ++i) {
    struct timespec t = {0, 20000000};
    syscall(SYS_nanosleep, &t, NULL);  // the real one: usleep and nanosleep are virtual here
    scratch = foz_size("/tmp/mesa-shaders/mesa_shader_cache_sf", NULL);
  }
  printf("scratch %ld\n", scratch);
  if (foz_size("/glgrade/shader-cache/mesa_shader_cache_sf", db) >= 0) {
    int fd = open(db, O_WRONLY | O_APPEND);
    printf("db %s\n", fd >= 0 && write(fd, "x", 1) == 1 ? "written" : "refused");
  }
}
)";

std::string program(bool blend) {
  return std::string(kReport) +
         aux_program("",
                     std::string("glClearColor(0,0,0,1); glClear(GL_COLOR_BUFFER_BIT);\n") +
                         (blend ? "glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE);\n" : "") +
                         "glColor3f(1,0,0); glRectf(50, 50, 150, 150); glFlush(); report();",
                     "");
}

long db_bytes(const std::string& dir) {
  long n = 0;
  for (const std::string& db : sandbox::shader_databases(dir))
    n += static_cast<long>(fs::file_size(dir + "/" + db + ".foz"));
  return n;
}

class ShaderCacheTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_FALSE(db_.empty()) << dir_.why; }

  RunOut run_with(Mode mode, bool blend, run::RunnerPool* pool = nullptr) {
    Program p{{{"patrat.c", program(blend)}}, nullptr, true};
    p.shader_cache = {mode, db_};
    p.pool = pool;
    RunOut r = run(p);
    EXPECT_EQ(r.run["verdict"], "ok") << r.run.dump(2);
    return r;
  }

  ShaderDbDir dir_{"shaders"};
  const std::string& db_ = dir_.db;
};

TEST_F(ShaderCacheTest, AReferencesShadersAreFoundByTheNextRunWithTheSameFrames) {
  const RunOut off = run_with(Mode::off, false);
  EXPECT_EQ(off.run.value("stdout", "").find("scratch"), 0u) << off.run.dump(2);
  EXPECT_NE(off.run.value("stdout", "").find("scratch -1"), std::string::npos);  // no cache
  EXPECT_EQ(db_bytes(db_), 0);

  const RunOut wrote = run_with(Mode::write, false);
  EXPECT_NE(wrote.run.value("stdout", "").find("db written"), std::string::npos);
  const long written = db_bytes(db_);
  EXPECT_GT(written, 16);  // more than Fossilize's header
  // What the writing box made is its UID's alone: no slot's box, no other user may change it.
  int files = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(db_)) {
    struct stat st {};
    ASSERT_EQ(::lstat(e.path().c_str(), &st), 0);
    EXPECT_EQ(st.st_uid, sandbox::kShaderWriterUid) << e.path();
    EXPECT_EQ(st.st_mode & (S_IWGRP | S_IWOTH), 0u) << e.path();
    files += S_ISREG(st.st_mode);
  }
  EXPECT_GE(files, 2);

  const RunOut read = run_with(Mode::read, false);
  // Every variant came from the database: Mesa's own cache holds its header alone.
  EXPECT_NE(read.run.value("stdout", "").find("scratch 16\n"), std::string::npos)
      << read.run.dump(1);
  EXPECT_EQ(read.run["captures"][0]["sha256"], off.run["captures"][0]["sha256"]);
  EXPECT_EQ(read.run["captures"][0]["sha256"], wrote.run["captures"][0]["sha256"]);
}

TEST_F(ShaderCacheTest, AStudentsRunCompilesWhatIsMissingAndCannotWriteTheDatabase) {
  run_with(Mode::write, false);
  const long before = db_bytes(db_);
  const RunOut blended = run_with(Mode::read, true);  // a state the reference never drew
  const std::string out = blended.run.value("stdout", "");
  EXPECT_NE(out.find("db refused"), std::string::npos) << out;
  EXPECT_EQ(out.find("scratch 16\n"), std::string::npos) << out;  // it compiled its own
  EXPECT_EQ(out.find("scratch -1"), std::string::npos) << out;
  EXPECT_EQ(db_bytes(db_), before);
  const RunOut plain = run_with(Mode::off, true);
  EXPECT_EQ(blended.run["captures"][0]["sha256"], plain.run["captures"][0]["sha256"]);
}

TEST_F(ShaderCacheTest, AnEmptyDatabaseIsNoCacheAtAll) {
  const RunOut r = run_with(Mode::read, false);
  EXPECT_NE(r.run.value("stdout", "").find("scratch -1"), std::string::npos);
  EXPECT_EQ(db_bytes(db_), 0);
}

TEST_F(ShaderCacheTest, AWritingRunNeverTakesAPooledRunnerThatReads) {
  sandbox::Policy policy;
  policy.slot = 20;
  run::RunnerPool pool(run::Install::from_build(), policy, run::StepLimits().run, 1,
                       {Mode::read, db_});
  pool.refill();
  EXPECT_EQ(run_with(Mode::write, false, &pool).run.value("runner", ""), "started");
  EXPECT_EQ(pool.waiting(), 1u);
  EXPECT_EQ(run_with(Mode::read, false, &pool).run.value("runner", ""), "pooled");
  // A pool is never made to write.
  run::RunnerPool writing(run::Install::from_build(), policy, run::StepLimits().run, 1,
                          {Mode::write, db_});
  EXPECT_EQ(writing.shader_cache().mode, Mode::off);
  // Nor made to read nothing: a run without a cache still takes its runners.
  run::RunnerPool no_folder(run::Install::from_build(), policy, run::StepLimits().run, 1,
                            {Mode::read, ""});
  no_folder.refill();
  EXPECT_EQ(run_with(Mode::off, false, &no_folder).run.value("runner", ""), "pooled");
}

TEST(ShaderDbFolder, RefusesAFolderTheSlotsCannotReach) {
  const fs::path root =
      fs::temp_directory_path() / ("glgrade-shaders-closed-" + std::to_string(::getpid()));
  fs::create_directories(root);
  ::chmod(root.c_str(), 0700);
  std::string why;
  EXPECT_EQ(run::shader_db_folder(root.string(), &why), "");
  EXPECT_NE(why.find("may not be searched"), std::string::npos) << why;
  ::chmod(root.c_str(), 0755);
  EXPECT_NE(run::shader_db_folder(root.string(), &why), "");
  fs::remove_all(root);
}

// The folder's access ACL as libacl writes it ("user::rwx\nuser:62000:rwx\n...").
std::string sandbox_acl_text(const std::string& path) {
  acl_t a = acl_get_file(path.c_str(), ACL_TYPE_ACCESS);
  if (!a) return "";
  char* t = acl_to_text(a, nullptr);
  std::string out = t ? t : "";
  if (t) acl_free(t);
  acl_free(a);
  return out;
}

// The folder of the earlier scheme, which every user and every slot could write, is neither
// used nor left; the new one is the host's, 0755, and its writer's by an ACL entry.
TEST(ShaderDbFolder, AnEarlierFolderEveryoneCouldWriteIsRemovedAndTheNewOneIsTheWritersAlone) {
  const fs::path root =
      fs::temp_directory_path() / ("glgrade-shaders-old-" + std::to_string(::getpid()));
  const fs::path old = root / "shaders" / "0123456789abcdef";
  fs::create_directories(old / "mesa_shader_cache_sf" / "abc" / "llvmpipe");
  std::ofstream(old / "mesa_shader_cache_sf" / "abc" / "llvmpipe" / "foz_cache.foz") << "x";
  fs::permissions(old, fs::perms::all);
  std::ofstream(root / "shaders" / "notes.txt") << "not a machine's folder\n";
  std::string why;
  const std::string made = run::shader_db_folder(root.string(), &why);
  ASSERT_NE(made, "") << why;
  EXPECT_FALSE(fs::exists(old));
  EXPECT_TRUE(fs::exists(root / "shaders" / "notes.txt"));
  EXPECT_NE(fs::path(made).filename().string().find(std::to_string(sandbox::kShaderWriterUid)),
            std::string::npos);
  struct stat st {};
  ASSERT_EQ(::stat(made.c_str(), &st), 0);
  EXPECT_EQ(st.st_uid, ::geteuid());
  EXPECT_EQ(st.st_mode & S_IWOTH, 0u);
  if (sandbox::keeps_acls(made)) {
    const std::string acl = sandbox_acl_text(made);
    EXPECT_NE(acl.find("user:" + std::to_string(sandbox::kShaderWriterUid) + ":rwx"),
              std::string::npos)
        << acl;
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace glgrade::testing
