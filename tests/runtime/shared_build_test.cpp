// The grade's one gcc build (run/shared_build.h): kept only when the build folder holds one
// plain file, placed only as a new file of the next run's own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "harness.h"
#include "run/shared_build.h"

namespace glgrade::run {
namespace {
namespace fs = std::filesystem;

using testing::read_bytes;

struct WorkDir : testing::ScratchDir {
  WorkDir() : ScratchDir("shared-build") { fs::create_directories(path + "/build"); }
};

const nlohmann::json kCompile = {{"ok", true},
                                 {"compiler", "gcc"},
                                 {"not_tcc", "robot.cpp is C++"},
                                 {"step", {{"cpu_seconds", 0.15}}}};

TEST(SharedBuild, ABuiltObjectIsPlacedInTheNextRunsFolderWithItsCompileNotItsStep) {
  WorkDir first, next;
  std::ofstream(first.path + "/build/student.so", std::ios::binary) << std::string("\x7f" "ELF\0so", 7);
  SharedBuild shared;
  keep_build(shared, first.path, kCompile);
  const std::optional<nlohmann::json> c = place_build(shared, next.path);
  ASSERT_TRUE(c);
  EXPECT_EQ(read_bytes(next.path + "/build/student.so"), std::string("\x7f" "ELF\0so", 7));
  EXPECT_EQ((*c)["reused"], true);
  EXPECT_EQ((*c)["not_tcc"], "robot.cpp is C++");
  EXPECT_FALSE(c->contains("step"));
}

TEST(SharedBuild, NothingIsKeptFromALinkOrAnEmptyFolderAndNothingIsPlacedThen) {
  WorkDir first, next;
  SharedBuild shared;
  keep_build(shared, first.path, kCompile);  // no student.so
  EXPECT_TRUE(shared.so.empty());
  std::ofstream(first.path + "/secret") << "not the build's";
  fs::create_symlink(first.path + "/secret", first.path + "/build/student.so");
  keep_build(shared, first.path, kCompile);
  EXPECT_TRUE(shared.so.empty());
  EXPECT_FALSE(place_build(shared, next.path));
  EXPECT_FALSE(fs::exists(next.path + "/build/student.so"));
}

TEST(SharedBuild, APlacedObjectNeverGoesThroughWhatIsAlreadyThere) {
  WorkDir first, next;
  std::ofstream(first.path + "/build/student.so") << "so";
  SharedBuild shared;
  keep_build(shared, first.path, kCompile);
  std::ofstream(next.path + "/elsewhere") << "kept";
  fs::create_symlink(next.path + "/elsewhere", next.path + "/build/student.so");
  EXPECT_FALSE(place_build(shared, next.path));
  EXPECT_EQ(read_bytes(next.path + "/elsewhere"), "kept");
}

}  // namespace
}  // namespace glgrade::run
