// kill -9 of a grading worker, and of the whole server, in the middle of a grade, on both
// databases: the job stays leased until its lease ends, is taken again, and the submission is
// graded exactly once. A restart resumes the queue; SIGTERM stops within 10 s.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "service_fixture.h"
#include "store.h"

namespace glgrade::test {
namespace {

// The reference solution, slowed down before its window opens so that a grade takes long
// enough to be killed in the middle of (it still gets full marks).
std::string slow_reference() {
  std::string src = read_source("reference_labs/lab02/app1_patrat.c");
  const std::string at = "    auxInitDisplayMode(";
  const size_t p = src.find(at);
  if (p == std::string::npos) throw std::runtime_error("reference changed: no auxInitDisplayMode");
  src.insert(p, "    { volatile unsigned long i; for (i = 0; i < 400000000UL; i++) ; }\n");
  return src;
}

bool running(const json& s) {
  return s["status"] == "running";
}

class FaultTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    data_ = temp_dir("fault");
    db_ = fresh_db(GetParam());
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(data_, ec);
  }
  std::vector<std::string> where() const {
    std::vector<std::string> a = {"--data", data_};
    if (!db_.empty()) a.insert(a.end(), {"--db", db_});
    return a;
  }
  std::vector<std::string> args(std::vector<std::string> a) const {
    for (const std::string& w : where()) a.push_back(w);
    return a;
  }
  std::string data_, db_;
};

TEST_P(FaultTest, AWorkerKilledMidGradeLeavesTheJobToBeGradedOnceByAnother) {
  // The API in this process, without workers; the workers are processes of their own.
  TestService api(GetParam(), 0, [&](server::Config& c) {
    c.data_dir = data_;
    c.db = db_;
  });
  Http ana = api.user("ana");
  auto r = ana.submit({{"patrat.c", slow_reference()}});
  ASSERT_EQ(r->status, 202);
  const int64_t id = json::parse(r->body)["id"];
  {
    ChildProcess w1(
        args({"worker", "--workers", "1", "--lease-seconds", "2", "--slot-base", "16"}));
    ana.wait_for(id, running, 120);
    w1.kill9();
  }
  const json after_kill = ana.get_json("/api/v1/submissions/" + std::to_string(id));
  EXPECT_EQ(after_kill["status"], "running") << "still leased by the dead worker";
  EXPECT_EQ(after_kill["attempts"], 1);
  ChildProcess w2(args({"worker", "--workers", "1", "--lease-seconds", "2", "--slot-base", "24"}));
  const json done = ana.wait_done(id, 180);
  EXPECT_EQ(done["status"], "graded") << done.dump();
  EXPECT_EQ(done["score"], 10);
  EXPECT_EQ(done["attempts"], 2) << "taken again after the lease ended";
  EXPECT_EQ(api.service().store().grades_of(id), 1) << "graded exactly once";
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(w2.terminate_and_wait(), 0) << w2.output();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
}

TEST_P(FaultTest, AServerKilledMidGradeResumesTheQueueWhenRestarted) {
  const std::vector<std::string> serve = {"serve",     "--listen",    "127.0.0.1:0",
                                          "--workers", "1",           "--lease-seconds",
                                          "2",         "--slot-base", "32"};
  std::string token;
  int64_t id = 0;
  {
    ChildProcess s1(args(serve));
    Http admin(s1.port());
    admin.login("admin", kAdminPassword);
    token = admin.token();
    auto r = admin.submit({{"patrat.c", slow_reference()}});
    ASSERT_EQ(r->status, 202) << r->body;
    id = json::parse(r->body)["id"];
    admin.wait_for(id, running, 120);
    s1.kill9();
  }
  ChildProcess s2(args(serve));
  Http admin(s2.port());
  admin.set_token(token);  // tokens, like everything else, outlive the process
  const json done = admin.wait_done(id, 180);
  EXPECT_EQ(done["status"], "graded") << done.dump();
  EXPECT_EQ(done["score"], 10);
  EXPECT_EQ(done["attempts"], 2);
  {
    auto store = server::open_store(db_, data_, 1);
    EXPECT_EQ(store->grades_of(id), 1) << "graded exactly once";
    EXPECT_EQ(store->submissions({}).size(), 1u);
  }
  // A submission accepted (202) is durable: the next process sees it whatever happens.
  auto r = admin.submit({{"patrat.c", read_source("reference_labs/lab02/app1_patrat.c")}});
  ASSERT_EQ(r->status, 202);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(s2.terminate_and_wait(), 0) << s2.output();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10))
      << "SIGTERM within 10 s";
  auto store = server::open_store(db_, data_, 1);
  const auto last = store->submission(json::parse(r->body)["id"]);
  ASSERT_TRUE(last);
  EXPECT_TRUE(last->status == "graded" || last->status == "queued")
      << "finished, or given back to the queue: " << last->status;
}

INSTANTIATE_TEST_SUITE_P(Backends, FaultTest, ::testing::Values("sqlite", "postgresql"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace glgrade::test
