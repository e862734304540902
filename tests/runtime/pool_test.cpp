// Runners started ahead of time: a pooled run must be indistinguishable from a started one,
// whatever the program does, however long the runner waited.
#include "run/pool.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "harness.h"

namespace glgrade::testing {
namespace {

const std::string kRed = red_square_program();

run::RunnerPool make_pool(sandbox::Isolation iso, double wall_seconds = 20) {
  sandbox::Policy p;
  p.isolation = iso;
  p.slot = 10;
  sandbox::Limits l = run::StepLimits().run;
  l.wall_seconds = wall_seconds;
  return run::RunnerPool(run::Install::from_build(), p, l, 1);
}

class PoolTest : public ::testing::TestWithParam<sandbox::Isolation> {};

TEST_P(PoolTest, PooledRunDrawsTheSameAsAStartedOne) {
  run::RunnerPool pool = make_pool(GetParam());
  pool.refill();
  ASSERT_EQ(pool.waiting(), 1u);
  Program p{{{"patrat.c", kRed}}, nullptr, GetParam() == sandbox::Isolation::sandboxed};
  RunOut cold = run(p);
  p.pool = &pool;
  RunOut warm = run(p);
  EXPECT_EQ(pool.waiting(), 0u);
  EXPECT_EQ(cold.run.value("runner", ""), "started");
  EXPECT_EQ(warm.run.value("runner", ""), "pooled");
  EXPECT_EQ(warm.run["verdict"], "ok") << warm.run.dump(2);
  EXPECT_EQ(warm.run["outcome"], "finished");
  EXPECT_EQ(warm.run["captures"][0]["sha256"], cold.run["captures"][0]["sha256"]);
  EXPECT_EQ(warm.run["trace"], cold.run["trace"]);
  // Empty pool: the run starts its own runner.
  RunOut again = run(p);
  EXPECT_EQ(again.run.value("runner", ""), "started");
  EXPECT_EQ(again.run["captures"][0]["sha256"], cold.run["captures"][0]["sha256"]);
}

TEST_P(PoolTest, WallTimeCountsFromTheProgramNotFromTheRunnersStart) {
  run::RunnerPool pool = make_pool(GetParam(), 1.0);
  pool.refill();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // longer than the wall limit
  Program p{{{"patrat.c", kRed}}, nullptr, GetParam() == sandbox::Isolation::sandboxed};
  p.pool = &pool;
  RunOut r = run(p);
  EXPECT_EQ(r.run.value("runner", ""), "pooled");
  EXPECT_EQ(r.run["verdict"], "ok") << r.run.dump(2);
  EXPECT_LT(r.run["run"]["wall_seconds"].get<double>(), 1.0);
}

TEST_P(PoolTest, WhatTccRefusesStillGetsGccAndItsDiagnostics) {
  run::RunnerPool pool = make_pool(GetParam());
  pool.refill();
  Program p{{{"patrat.c", "void main(void) { int x = ; }\n"}},
            nullptr,
            GetParam() == sandbox::Isolation::sandboxed};
  p.pool = &pool;
  RunOut r = run(p);
  EXPECT_EQ(r.run["verdict"], "compile_error");
  EXPECT_EQ(r.run["compile"].value("compiler", ""), "gcc");
  EXPECT_NE(r.run["compile"].value("diagnostics", "").find("patrat.c:1:"), std::string::npos);
}

TEST_P(PoolTest, CxxGoesToGccAndThePooledRunnerLoadsItsBuild) {
  run::RunnerPool pool = make_pool(GetParam());
  pool.refill();
  Program p{{{"patrat.cpp", kRed}}, nullptr, GetParam() == sandbox::Isolation::sandboxed};
  p.pool = &pool;
  RunOut r = run(p);
  EXPECT_EQ(r.run["compile"].value("compiler", ""), "gcc");
  EXPECT_EQ(r.run.value("runner", ""), "pooled");
  EXPECT_EQ(r.run["verdict"], "ok") << r.run.dump(2);
  EXPECT_EQ(r.frames.at("initial").at(100, 100), (std::array<int, 3>{255, 0, 0}));
}

TEST_P(PoolTest, ClosingThePoolKillsWaitingRunnersAndRemovesTheirFolders) {
  std::string work;
  {
    run::RunnerPool pool = make_pool(GetParam());
    pool.refill();
    std::unique_ptr<run::WarmRunner> w = pool.take();
    ASSERT_TRUE(w);
    work = w->work;
    EXPECT_TRUE(std::filesystem::is_directory(work + "/src"));
    pool.refill();
  }  // w and the pool's other runner are gone here
  EXPECT_FALSE(std::filesystem::exists(work));
}

INSTANTIATE_TEST_SUITE_P(Isolation, PoolTest,
                         ::testing::Values(sandbox::Isolation::unsafe_none,
                                           sandbox::Isolation::sandboxed),
                         [](const ::testing::TestParamInfo<sandbox::Isolation>& i) {
                           return i.param == sandbox::Isolation::sandboxed ? "Sandboxed"
                                                                           : "Unsandboxed";
                         });

}  // namespace
}  // namespace glgrade::testing
