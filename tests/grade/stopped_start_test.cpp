// A program stopped before its first frame in one scenario is not run again for the scenarios
// that start alike, nor one that did not compile built again (grade/stopped_start.h); every
// other run still happens.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "fixtures.h"
#include "harness/grade/pipeline.h"
#include "harness/grade/stopped_start.h"

namespace glgrade::grade {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using testing::RubricDir;

const char* kCriteria = R"([{"id": "runs", "kind": "runs", "points": 1,
    "title": {"ro": "a", "en": "b"}}])";

// A rubric of lab 2 whose scenarios are `scenarios` (a JSON array).
std::string rubric_with(const std::string& scenarios) {
  std::string text = testing::rubric_json("lab02/app1", "initial", kCriteria, 1);
  const std::string one = R"([{"id": "main", "script": {"steps": [{"capture": "initial"}]}}])";
  text.replace(text.find(one), one.size(), scenarios);
  return text;
}

json stopped(const json& captures = json::array()) {
  json j = testing::finished_run(captures);
  j["verdict"] = "time_limit";
  j["outcome"] = "timed_out";
  j["verdict_detail"] = "CPU time 2.0 s exceeded (limit 2.0 s)";
  return j;
}

// Grades a submission whose runs all end as `submission_run` says (the reference's finish, with
// `reference_cpu` seconds of CPU per scenario); returns the scenarios the submission ran.
struct Graded {
  std::vector<std::string> ran;
  std::map<std::string, json> runs;  // each scenario's run.json as written
};
Graded grade_with(const std::string& scenarios, const json& submission_run,
                  const std::vector<double>& reference_cpu = {}) {
  RubricDir dir;
  const Rubric r = dir.load("lab02/app1", rubric_with(scenarios));
  const std::string sub = dir.root() + "/patrat.c";
  std::ofstream(sub) << "int main(void) { for (;;) {} }\n";
  Environment env;
  env.cache_dir = dir.root() + "/cache";
  Graded g;
  size_t reference_runs = 0;
  env.run_program = [&](const run::Options& o) {
    fs::create_directories(o.out_dir);
    const std::string id = fs::path(o.out_dir).filename().string();
    if (o.out_dir.find(dir.root() + "/out/") != 0) {  // the reference's
      json j = testing::finished_run(json::array({{{"name", "initial"}}}));
      const size_t i = reference_runs++;
      j["run"] = {{"cpu_seconds", i < reference_cpu.size() ? reference_cpu[i] : 0.1}};
      return j;
    }
    g.ran.push_back(id);
    return submission_run;
  };
  grade_submission(r, {sub}, dir.root() + "/out", Lang::en, env);
  for (const Scenario& s : r.scenarios) {
    std::ifstream in(dir.root() + "/out/runs/" + s.id + "/run.json");
    g.runs[s.id] = json::parse(in);
  }
  return g;
}

const char* kThree = R"([
  {"id": "a", "script": {"window": {"width": 300, "height": 200}, "steps": [{"capture": "initial"}]}},
  {"id": "b", "script": {"window": {"width": 300, "height": 200}, "steps": [{"key": "UP"}, {"capture": "up"}]}},
  {"id": "c", "script": {"window": {"width": 400, "height": 200}, "steps": [{"capture": "wide"}]}}])";

TEST(StoppedStart, ALoopBeforeTheFirstFrameIsNotRunAgainForAScenarioThatStartsAlike) {
  const Graded g = grade_with(kThree, stopped());
  EXPECT_EQ(g.ran, (std::vector<std::string>{"a", "c"}));  // c's window differs
  const json& b = g.runs.at("b");
  EXPECT_EQ(b["verdict"], "time_limit");
  EXPECT_EQ(b["stopped_like"], "a");
  EXPECT_EQ(b["runner"], "not run");
  EXPECT_NE(b["verdict_detail"].get<std::string>().find("CPU time 2.0 s exceeded"),
            std::string::npos);
  EXPECT_EQ(b["script"]["steps"][0]["key"], "UP");  // its own script, for the feedback
  EXPECT_FALSE(b.contains("run")) << "no accounting for a run not made";
  EXPECT_FALSE(g.runs.at("c").contains("stopped_like"));
}

TEST(StoppedStart, ARunStoppedAfterItsFirstFrameSpeaksForNoOther) {
  const Graded g = grade_with(kThree, stopped(json::array({{{"name", "initial"}}})));
  EXPECT_EQ(g.ran, (std::vector<std::string>{"a", "b", "c"}));
}

TEST(StoppedStart, OnlyATimeLimitSpeaksForTheOthers) {
  json crashed = stopped();
  crashed["verdict"] = "runtime_error";
  EXPECT_EQ(grade_with(kThree, crashed).ran, (std::vector<std::string>{"a", "b", "c"}));
}

TEST(StoppedStart, AScriptThatMayPlaySomethingBeforeItsFirstCaptureSpeaksForNoOther) {
  // A key first: zero captures does not mean nothing was played. An at_ms capture first: reaching
  // it waits, and a wait calls the idle function.
  for (const char* first : {R"({"key": "UP"}, {"capture": "initial"})",
                            R"({"capture": "initial", "at_ms": 500})"}) {
    const std::string scenarios =
        std::string(R"([{"id": "a", "script": {"steps": [)") + first + R"(]}},
          {"id": "b", "script": {"steps": [{"capture": "other"}]}}])";
    EXPECT_EQ(grade_with(scenarios, stopped()).ran, (std::vector<std::string>{"a", "b"})) << first;
  }
}

TEST(StoppedStart, TheScenarioWithTheMostCpuRunsFirstAndSpeaksForTheOthers) {
  const char* two = R"([{"id": "a", "script": {"steps": [{"capture": "initial"}]}},
    {"id": "b", "script": {"steps": [{"capture": "other"}]}}])";
  // b's reference took 0.35 s: b gets 3.5 s, a 2 s. Run first, b stopped says what a would do.
  Graded g = grade_with(two, stopped(), {0.1, 0.35});
  EXPECT_EQ(g.ran, (std::vector<std::string>{"b"}));
  EXPECT_EQ(g.runs.at("a").value("stopped_like", ""), "b");
  g = grade_with(two, stopped(), {0.35, 0.1});
  EXPECT_EQ(g.ran, (std::vector<std::string>{"a"}));
  EXPECT_EQ(g.runs.at("b").value("stopped_like", ""), "a");
}

TEST(StoppedStart, AnotherIdleTickIsAnotherStart) {
  const char* ticks = R"([{"id": "a", "script": {"steps": [{"capture": "initial"}]}},
    {"id": "b", "script": {"idle_tick_ms": 20, "steps": [{"capture": "other"}]}}])";
  EXPECT_EQ(grade_with(ticks, stopped()).ran, (std::vector<std::string>{"a", "b"}));
}

TEST(StoppedStart, MoreCpuOrWallTimeThanTheStoppedRunHadIsNotAlike) {
  Scenario a{"a", script::parse(json::parse(R"({"steps": [{"capture": "initial"}]})")), {}};
  Scenario b{"b", script::parse(json::parse(R"({"steps": [{"key": "UP"}]})")), {}};
  sandbox::Limits limits;
  limits.cpu_seconds = 2;
  limits.wall_seconds = 10;
  const auto st = stopped_before_first_frame(a, limits, stopped());
  ASSERT_TRUE(st.has_value());
  EXPECT_TRUE(starts_alike(*st, b, limits));
  sandbox::Limits more = limits;
  more.cpu_seconds = 2.01;
  EXPECT_FALSE(starts_alike(*st, b, more));
  more = limits;
  more.wall_seconds = 10.5;
  EXPECT_FALSE(starts_alike(*st, b, more));
  sandbox::Limits less = limits;
  less.cpu_seconds = 1.5;
  EXPECT_TRUE(starts_alike(*st, b, less));
}

json not_compiled(const char* verdict) {
  json j = testing::finished_run(json::array());
  j["verdict"] = verdict;
  j["outcome"] = "not_run";
  j["compile"] = {{"ok", false}, {"compiler", "gcc"}, {"diagnostics", "patrat.c:6: error: expected ';'"}};
  return j;
}

TEST(NotCompiled, ACompileErrorIsNotBuiltAgainForAnyOtherScenario) {
  const Graded g = grade_with(kThree, not_compiled("compile_error"));
  EXPECT_EQ(g.ran, (std::vector<std::string>{"a"}));  // c's other window changes no build
  for (const char* id : {"b", "c"}) {
    const json& j = g.runs.at(id);
    EXPECT_EQ(j["verdict"], "compile_error") << id;
    EXPECT_EQ(j["compiled_like"], "a") << id;
    EXPECT_EQ(j["runner"], "not run") << id;
    EXPECT_EQ(j["compile"]["diagnostics"], "patrat.c:6: error: expected ';'") << id;
    EXPECT_FALSE(j.contains("run")) << id;
  }
  EXPECT_EQ(g.runs.at("b")["script"]["steps"][0]["key"], "UP");
  EXPECT_FALSE(g.runs.at("a").contains("compiled_like"));
}

TEST(NotCompiled, ACompileThatRanOutOfTimeIsBuiltAgain) {
  const Graded g = grade_with(kThree, not_compiled("compile_timeout"));
  EXPECT_EQ(g.ran, (std::vector<std::string>{"a", "b", "c"}));
}

TEST(NotCompiled, AProgramThatCompiledSpeaksForNoOther) {
  const Graded g = grade_with(kThree, testing::finished_run(json::array({{{"name", "initial"}}})));
  EXPECT_EQ(g.ran, (std::vector<std::string>{"a", "b", "c"}));
}

}  // namespace
}  // namespace glgrade::grade
