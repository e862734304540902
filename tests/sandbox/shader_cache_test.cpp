// How a box is given llvmpipe's shader cache (sandbox/shader_cache.h): nothing unless asked, a
// database only read-only unless writing was asked for, and only the databases Mesa made that
// nobody but the writer could have written.
#include "sandbox/shader_cache.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "sandbox/chain.h"

namespace glgrade::sandbox {
namespace {
namespace fs = std::filesystem;
using Mode = ShaderCache::Mode;

class ShaderCacheArgs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("glgrade-sc-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A database as Mesa lays it out, under the build id `id`.
  void make_db(const std::string& id) {
    const fs::path d = dir_ / "mesa_shader_cache_sf" / id / "llvmpipe";
    fs::create_directories(d);
    std::ofstream(d / "foz_cache.foz") << "x";
    std::ofstream(d / "foz_cache_idx.foz") << "x";
  }
  std::vector<std::string> args(Mode m) {
    std::vector<std::string> a;
    EXPECT_EQ(append_shader_cache_args({m, dir_.string()}, &a), "");
    return a;
  }
  static bool has(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  }
  fs::path dir_;
};

TEST_F(ShaderCacheArgs, OffGivesNothingAndDisablesTheCache) {
  make_db("abc123");
  EXPECT_TRUE(args(Mode::off).empty());
  EXPECT_EQ(shader_cache_environment({Mode::off, dir_.string()}),
            std::vector<std::string>{"MESA_SHADER_CACHE_DISABLE=true"});
}

TEST_F(ShaderCacheArgs, ReadBindsTheFolderReadOnlyAndListsItsDatabases) {
  make_db("abc123");
  make_db("def456");
  const auto a = args(Mode::read);
  EXPECT_EQ(a, (std::vector<std::string>{"--ro-bind", dir_.string(), kBoxShaderCache}));
  const auto env = shader_cache_environment({Mode::read, dir_.string()});
  EXPECT_TRUE(has(env, std::string("MESA_SHADER_CACHE_DIR=") + kBoxShaderScratch));
  EXPECT_TRUE(has(env, "MESA_DISK_CACHE_SINGLE_FILE=1"));
  const std::string up = "../../../../../glgrade/shader-cache/mesa_shader_cache_sf/";
  EXPECT_TRUE(has(env, "MESA_DISK_CACHE_READ_ONLY_FOZ_DBS=" + up + "abc123/llvmpipe/foz_cache," +
                           up + "def456/llvmpipe/foz_cache"));
}

TEST_F(ShaderCacheArgs, ReadWithoutADatabaseIsOff) {
  make_db("not-hex!");  // not a folder Mesa would make
  fs::create_directories(dir_ / "mesa_shader_cache_sf" / "abc" / "llvmpipe");  // no files
  EXPECT_TRUE(args(Mode::read).empty());
  EXPECT_EQ(shader_cache_environment({Mode::read, dir_.string()}),
            std::vector<std::string>{"MESA_SHADER_CACHE_DISABLE=true"});
}

TEST_F(ShaderCacheArgs, WriteBindsTheFolderWritableAsMesasOwn) {
  EXPECT_EQ(args(Mode::write), (std::vector<std::string>{"--bind", dir_.string(), kBoxShaderCache}));
  const auto env = shader_cache_environment({Mode::write, dir_.string()});
  EXPECT_TRUE(has(env, std::string("MESA_SHADER_CACHE_DIR=") + kBoxShaderCache));
  EXPECT_FALSE(std::any_of(env.begin(), env.end(), [](const std::string& e) {
    return e.rfind("MESA_DISK_CACHE_READ_ONLY", 0) == 0;
  }));
}

TEST_F(ShaderCacheArgs, AMissingFolderIsAnErrorOfTheSpec) {
  std::vector<std::string> a;
  EXPECT_NE(append_shader_cache_args({Mode::write, (dir_ / "gone").string()}, &a), "");
  EXPECT_NE(append_shader_cache_args({Mode::read, "relative/dir"}, &a), "");
  EXPECT_TRUE(a.empty());
}

TEST_F(ShaderCacheArgs, NoMoreThanMesaOpens) {
  for (int i = 0; i < 9; ++i) make_db("a" + std::to_string(i));
  EXPECT_EQ(shader_databases(dir_.string()).size(), 7u);
}

// Every run that reads a database executes what it holds: one that anybody else could have
// written (the world-writable files of the earlier scheme, a folder of another UID, a link) is
// left out, and the others are still read.
TEST_F(ShaderCacheArgs, ADatabaseOthersCouldHaveWrittenIsNotListed) {
  const std::string sf = "mesa_shader_cache_sf/";
  make_db("a0");  // the host's own, 0644
  make_db("a1");
  fs::permissions(dir_ / sf / "a1/llvmpipe/foz_cache.foz", fs::perms::all & ~fs::perms::owner_exec &
                                                               ~fs::perms::group_exec & ~fs::perms::others_exec);
  make_db("a2");
  fs::permissions(dir_ / sf / "a2/llvmpipe", fs::perms::group_write, fs::perm_options::add);
  make_db("a3");
  fs::remove(dir_ / sf / "a3/llvmpipe/foz_cache_idx.foz");
  fs::create_symlink(dir_ / sf / "a0/llvmpipe/foz_cache_idx.foz",
                     dir_ / sf / "a3/llvmpipe/foz_cache_idx.foz");
  std::vector<std::string> expected = {sf + "a0/llvmpipe/foz_cache"};
  if (::geteuid() == 0) {
    make_db("a4");  // Mesa's files as the writer makes them: kept
    for (const char* f : {"a4", "a4/llvmpipe", "a4/llvmpipe/foz_cache.foz", "a4/llvmpipe/foz_cache_idx.foz"})
      ASSERT_EQ(::chown((dir_ / sf / f).c_str(), kShaderWriterUid, kShaderWriterUid), 0);
    expected.push_back(sf + "a4/llvmpipe/foz_cache");
    make_db("a5");  // a slot's UID, as a student's box would be
    ASSERT_EQ(::chown((dir_ / sf / "a5/llvmpipe/foz_cache.foz").c_str(), kSlotUidBase, kSlotUidBase), 0);
  }
  EXPECT_EQ(shader_databases(dir_.string()), expected);
  // A folder every user may write holds nothing to trust.
  fs::permissions(dir_, fs::perms::all);
  EXPECT_TRUE(shader_databases(dir_.string()).empty());
  EXPECT_TRUE(args(Mode::read).empty());
}

}  // namespace
}  // namespace glgrade::sandbox
