// Which runs of a grade may write llvmpipe's shader database (sandbox::ShaderCache): the
// installation's own references, once per render; everything else only reads it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fixtures.h"
#include "harness/grade/pipeline.h"
#include "harness/grade/references.h"

namespace glgrade::grade {
namespace {
namespace fs = std::filesystem;
using Mode = sandbox::ShaderCache::Mode;
using testing::RubricDir;
using testing::rubric_json;

class ShaderCacheFor : public ::testing::Test {
 protected:
  ShaderCacheFor() : rubric(dir.load("lab02/app1", rubric_json("lab02/app1", "initial", kRuns, 1))) {
    cache = dir.root() + "/cache";
    sub = dir.root() + "/patrat.c";
    std::ofstream(sub) << "int main(void) { return 0; }\n";
    env.cache_dir = cache;
    env.shader_db = dir.root() + "/shaders";
    // Records each run's shader cache; every run "finishes" without drawing.
    env.run_program = [this](const run::Options& o) {
      modes.push_back(o.shader_cache.mode);
      EXPECT_TRUE(o.shader_cache.mode == Mode::off || o.shader_cache.host_dir == env.shader_db);
      fs::create_directories(o.out_dir);
      return testing::finished_run();
    };
  }
  std::vector<Mode> grade_once() {
    modes.clear();
    grade_submission(rubric, {sub}, dir.root() + "/out", Lang::en, env);
    return modes;
  }
  static constexpr const char* kRuns =
      R"([{"id": "runs", "kind": "runs", "points": 1, "title": {"ro": "a", "en": "b"}}])";

  RubricDir dir;
  Rubric rubric;
  std::string cache, sub;
  Environment env;
  std::vector<Mode> modes;
};

TEST_F(ShaderCacheFor, AnInstallationsReferenceWritesOnceAndEveryOtherRunReads) {
  env.references_write_shaders = true;
  EXPECT_EQ(grade_once(), (std::vector<Mode>{Mode::write, Mode::read}));
  EXPECT_EQ(grade_once(), (std::vector<Mode>{Mode::read})) << "the render is kept";
}

TEST_F(ShaderCacheFor, AnUploadedReferenceOnlyReads) {
  EXPECT_EQ(grade_once(), (std::vector<Mode>{Mode::read, Mode::read}));
  EXPECT_EQ(grade_once(), (std::vector<Mode>{Mode::read}));
}

TEST_F(ShaderCacheFor, ARenderKeptFromBeforeTheDatabaseIsMadeAgainOnceToWriteIt) {
  EXPECT_EQ(grade_once(), (std::vector<Mode>{Mode::read, Mode::read}));
  // The kept entry is not replaced (another grade may be reading its files): a file put in it
  // stays.
  std::string entry;
  for (const auto& e : fs::directory_iterator(cache + "/references"))
    if (e.is_directory()) entry = e.path().string();
  ASSERT_FALSE(entry.empty());
  std::ofstream(entry + "/being-read") << "x";
  env.references_write_shaders = true;
  EXPECT_EQ(grade_once(), (std::vector<Mode>{Mode::write, Mode::read}));
  EXPECT_TRUE(fs::exists(entry + "/being-read"));
  EXPECT_TRUE(fs::exists(entry + "/shaders-kept"));
  EXPECT_EQ(grade_once(), (std::vector<Mode>{Mode::read}));
  env.shader_db += "-elsewhere";  // another database: its shaders are not in this one
  EXPECT_EQ(grade_once(), (std::vector<Mode>{Mode::write, Mode::read}));
}

TEST_F(ShaderCacheFor, NoDatabaseNoCache) {
  env.shader_db.clear();
  env.references_write_shaders = true;
  EXPECT_EQ(grade_once(), (std::vector<Mode>{Mode::off, Mode::off}));
}

}  // namespace
}  // namespace glgrade::grade
