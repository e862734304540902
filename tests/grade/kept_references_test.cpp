// Reference cache entries kept in memory (kept_references.h): read from disk once, read again
// when the entry on disk is made again, and the least recently used let go beyond the budget.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fixtures.h"
#include "harness/grade/kept_references.h"

namespace glgrade::grade {
namespace {
namespace fs = std::filesystem;

// An entry folder with a run.json of `text`.
std::string entry(const std::string& root, const std::string& name, const std::string& text) {
  const std::string dir = root + "/" + name;
  fs::create_directories(dir);
  const std::string tmp = dir + "/run.json.tmp";
  std::ofstream(tmp) << text;
  fs::rename(tmp, dir + "/run.json");  // as the cache replaces an entry: a new file
  return dir;
}

// A load that counts its calls and gives a run with one frame of `side` x `side` pixels.
struct Loader {
  int calls = 0;
  int side = 10;
  ScenarioRun operator()() {
    ++calls;
    ScenarioRun r;
    r.run = {{"n", calls}};
    r.frames["initial"] = cv::Mat(side, side, CV_8UC4, cv::Scalar(calls, 0, 0, 255));
    return r;
  }
};

TEST(KeptReferencesTest, AnEntryIsReadOnceAndItsFramesAreTheFirstReadsPixels) {
  testing::RubricDir root;
  const std::string dir = entry(root.root(), "a", "{}");
  KeptReferences kept(1 << 20);
  Loader load;
  const ScenarioRun first = kept.get(dir, std::ref(load));
  const ScenarioRun again = kept.get(dir, std::ref(load));
  EXPECT_EQ(load.calls, 1);
  EXPECT_EQ(again.run["n"], 1);
  EXPECT_EQ(again.frames.at("initial").data, first.frames.at("initial").data);
  EXPECT_EQ(kept.bytes(), 10u * 10 * 4);
}

TEST(KeptReferencesTest, AnEntryMadeAgainOnDiskIsReadAgain) {
  testing::RubricDir root;
  const std::string dir = entry(root.root(), "a", "{}");
  KeptReferences kept(1 << 20);
  Loader load;
  kept.get(dir, std::ref(load));
  entry(root.root(), "a", "{}");  // same text, a new file: another reference run wrote it
  EXPECT_EQ(kept.get(dir, std::ref(load)).run["n"], 2);
  EXPECT_EQ(kept.get(dir, std::ref(load)).run["n"], 2);
  EXPECT_EQ(load.calls, 2);
  EXPECT_EQ(kept.entries(), 1u);
}

TEST(KeptReferencesTest, BeyondTheBudgetTheLeastRecentlyUsedEntryGoesFirst) {
  testing::RubricDir root;
  const std::string a = entry(root.root(), "a", "{}"), b = entry(root.root(), "b", "{}"),
                    c = entry(root.root(), "c", "{}");
  const size_t one = 10 * 10 * 4;
  KeptReferences kept(2 * one);  // room for two
  Loader la, lb, lc;
  kept.get(a, std::ref(la));
  kept.get(b, std::ref(lb));
  kept.get(a, std::ref(la));  // a used last: b goes when c comes
  kept.get(c, std::ref(lc));
  EXPECT_EQ(kept.bytes(), 2 * one);
  kept.get(a, std::ref(la));
  kept.get(c, std::ref(lc));
  EXPECT_EQ(la.calls, 1);
  EXPECT_EQ(lc.calls, 1);
  kept.get(b, std::ref(lb));
  EXPECT_EQ(lb.calls, 2);
}

TEST(KeptReferencesTest, AnEntryLargerThanTheBudgetOrWithoutARunJsonIsNotKept) {
  testing::RubricDir root;
  const std::string dir = entry(root.root(), "a", "{}");
  KeptReferences kept(100);  // less than one 10x10 frame
  Loader load;
  kept.get(dir, std::ref(load));
  kept.get(dir, std::ref(load));
  EXPECT_EQ(load.calls, 2);
  EXPECT_EQ(kept.entries(), 0u);
  KeptReferences roomy(1 << 20);
  Loader none;
  roomy.get(root.root() + "/missing", std::ref(none));
  roomy.get(root.root() + "/missing", std::ref(none));
  EXPECT_EQ(none.calls, 2);
}

TEST(KeptReferencesTest, WhatTheLoadThrowsReachesTheCallerAndNothingIsKept) {
  testing::RubricDir root;
  const std::string dir = entry(root.root(), "a", "{}");
  KeptReferences kept(1 << 20);
  EXPECT_THROW(kept.get(dir, []() -> ScenarioRun { throw std::runtime_error("damaged"); }),
               std::runtime_error);
  EXPECT_EQ(kept.entries(), 0u);
}

}  // namespace
}  // namespace glgrade::grade
