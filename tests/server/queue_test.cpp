// The queue's rules on both databases, without HTTP or grading: leases, takeover after a lease
// ends, a stale holder refused, completion once, attempts used up, concurrent claimers.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>

#include "service_fixture.h"
#include "store.h"

namespace glgrade::test {
namespace {

using server::GradeRecord;
using server::Job;

class QueueTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    dir_ = temp_dir("queue");
    store_ = server::open_store(fresh_db(GetParam()), dir_, 8);
    user_ = store_->create_user("ana", "Ana", "student", "x");
    store_->create_course("sgc", "SGC");
  }
  void TearDown() override {
    store_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  int64_t submit() {
    return store_->create_submission(user_, "sgc", "lab02/app1", false, "sha",
                                     {{"a.c", "int main;"}});
  }
  GradeRecord grade(double score) {
    GradeRecord g;
    g.score = score;
    g.max_score = 10;
    g.verdict = "ok";
    g.rubric_version = "v1";
    g.grade_json = "{}";
    g.outputs = {{"evidence/x.png", "PNG"}};
    return g;
  }
  std::string dir_;
  std::unique_ptr<server::Store> store_;
  int64_t user_ = 0;
};

TEST_P(QueueTest, ASubmissionIsQueuedWithItsFilesInOneStep) {
  const int64_t id = submit();
  const auto s = store_->submission(id);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->status, "queued");
  ASSERT_EQ(s->files.size(), 1u);
  EXPECT_EQ(store_->submission_file(id, "a.c").value_or(""), "int main;");
  EXPECT_EQ(store_->jobs_by_state()["available"], 1);
}

TEST_P(QueueTest, ClaimTakesTheOldestJobAndMarksTheSubmissionRunning) {
  const int64_t first = submit();
  submit();
  const auto j = store_->claim("w1", 60000, 3);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->submission_id, first);
  EXPECT_EQ(j->attempt, 1);
  EXPECT_EQ(store_->submission(first)->status, "running");
  EXPECT_EQ(store_->submission(first)->stage, "compiling");
}

TEST_P(QueueTest, AJobWhoseLeaseIsRunningIsNotTakenAgain) {
  submit();
  ASSERT_TRUE(store_->claim("w1", 60000, 3));
  EXPECT_FALSE(store_->claim("w2", 60000, 3));
}

TEST_P(QueueTest, AJobWhoseLeaseEndedIsTakenAgainAndTheStaleHolderCannotFinishIt) {
  const int64_t id = submit();
  const auto first = store_->claim("w1", 1, 3);  // a lease of 1 ms: as if w1 died
  ASSERT_TRUE(first);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto second = store_->claim("w2", 60000, 3);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->id, first->id);
  EXPECT_EQ(second->attempt, 2);
  EXPECT_FALSE(store_->renew(*first, 60000)) << "the stale holder must learn it lost the job";
  EXPECT_FALSE(store_->complete(*first, grade(3)));
  EXPECT_TRUE(store_->complete(*second, grade(9)));
  EXPECT_EQ(store_->grades_of(id), 1);
  EXPECT_DOUBLE_EQ(store_->submission(id)->score.value_or(-1), 9);
}

TEST_P(QueueTest, CompletingTwiceWritesOneGrade) {
  const int64_t id = submit();
  const auto j = store_->claim("w1", 60000, 3);
  ASSERT_TRUE(j);
  EXPECT_TRUE(store_->complete(*j, grade(7)));
  EXPECT_FALSE(store_->complete(*j, grade(7)));
  EXPECT_EQ(store_->grades_of(id), 1);
  EXPECT_EQ(store_->output(id, "evidence/x.png").value_or(""), "PNG");
  EXPECT_EQ(store_->submission(id)->status, "graded");
}

TEST_P(QueueTest, RenewingKeepsTheJobFromOthers) {
  submit();
  const auto j = store_->claim("w1", 200, 3);
  ASSERT_TRUE(j);
  for (int i = 0; i < 4; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_TRUE(store_->renew(*j, 200));
  }
  EXPECT_FALSE(store_->claim("w2", 200, 3));
}

TEST_P(QueueTest, AJobWhoseWorkersAllDiedFailsWithTheReason) {
  const int64_t id = submit();
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(store_->claim("w", 1, 2));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_FALSE(store_->claim("w", 1, 2));
  const auto s = store_->submission(id);
  EXPECT_EQ(s->status, "failed");
  EXPECT_NE(s->error.find("killed or crashed"), std::string::npos) << s->error;
}

TEST_P(QueueTest, AFaultIsRetriedAndBadInputIsNot) {
  const int64_t a = submit(), b = submit();
  auto ja = store_->claim("w", 60000, 3);
  auto jb = store_->claim("w", 60000, 3);
  ASSERT_TRUE(ja && jb);
  EXPECT_TRUE(store_->fail(*ja, "internal error: disk full", true));
  EXPECT_TRUE(store_->fail(*jb, "no source among the files", false));
  EXPECT_EQ(store_->submission(a)->status, "queued");
  EXPECT_EQ(store_->submission(b)->status, "failed");
  EXPECT_EQ(store_->submission(b)->error, "no source among the files");
  const auto again = store_->claim("w", 60000, 3);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->submission_id, a);
  EXPECT_EQ(again->attempt, 2);
}

TEST_P(QueueTest, AJobGivenBackOnShutdownKeepsItsAttemptCount) {
  submit();
  auto j = store_->claim("w", 60000, 3);
  ASSERT_TRUE(j);
  store_->release(*j);
  auto k = store_->claim("w", 60000, 3);
  ASSERT_TRUE(k);
  EXPECT_EQ(k->attempt, 1);
}

TEST_P(QueueTest, ARegradeAddsOneJobOnlyWhenNoneWaits) {
  const int64_t id = submit();
  EXPECT_FALSE(store_->enqueue(id)) << "its first job still waits";
  auto j = store_->claim("w", 60000, 3);
  ASSERT_TRUE(store_->complete(*j, grade(5)));
  EXPECT_TRUE(store_->enqueue(id));
  EXPECT_FALSE(store_->enqueue(id));
  EXPECT_EQ(store_->submission(id)->status, "queued");
  EXPECT_DOUBLE_EQ(store_->submission(id)->score.value_or(-1), 5) << "the old grade stays readable";
}

TEST_P(QueueTest, ConcurrentClaimersNeverShareAJob) {
  constexpr int kJobs = 60;
  for (int i = 0; i < kJobs; ++i) submit();
  std::mutex mu;
  std::multiset<int64_t> taken;
  std::atomic<int> done{0};
  std::vector<std::thread> ts;
  for (int t = 0; t < 6; ++t)
    ts.emplace_back([&, t] {
      for (;;) {
        auto j = store_->claim("w" + std::to_string(t), 60000, 3);
        if (!j) return;
        {
          std::lock_guard<std::mutex> l(mu);
          taken.insert(j->id);
        }
        if (store_->complete(*j, grade(1))) ++done;
      }
    });
  for (auto& t : ts) t.join();
  EXPECT_EQ(done.load(), kJobs);
  EXPECT_EQ(taken.size(), static_cast<size_t>(kJobs));
  for (int64_t id : taken) EXPECT_EQ(taken.count(id), 1u) << "job " << id << " was claimed twice";
}

TEST_P(QueueTest, AnIdenticalResubmissionFindsTheEarlierGrade) {
  const int64_t a = submit();
  auto j = store_->claim("w", 60000, 3);
  ASSERT_TRUE(store_->complete(*j, grade(8)));
  EXPECT_TRUE(store_->same_grade("sha", "sgc", "lab02/app1", "v1"));
  EXPECT_FALSE(store_->same_grade("sha", "sgc", "lab02/app1", "v2")) << "another rubric version";
  EXPECT_FALSE(store_->same_grade("other", "sgc", "lab02/app1", "v1")) << "other files";
  const int64_t b = submit();
  auto k = store_->claim("w", 60000, 3);
  auto same = store_->same_grade("sha", "sgc", "lab02/app1", "v1");
  ASSERT_TRUE(store_->complete(*k, *same));
  EXPECT_EQ(store_->output(b, "evidence/x.png").value_or(""), "PNG") << "outputs shared with " << a;
}

TEST_P(QueueTest, AWaitingJobCountsTheWaitingJobsBeforeItAndNoOthers) {
  const int64_t a = submit(), b = submit(), c = submit();
  EXPECT_EQ(store_->jobs_ahead(a).value_or(-1), 0);
  EXPECT_EQ(store_->jobs_ahead(c).value_or(-1), 2);
  ASSERT_TRUE(store_->claim("w1", 60000, 3));  // a runs: it is no longer ahead of anyone
  EXPECT_FALSE(store_->jobs_ahead(a));
  EXPECT_EQ(store_->jobs_ahead(b).value_or(-1), 0);
  EXPECT_EQ(store_->jobs_ahead(c).value_or(-1), 1);
}

TEST_P(QueueTest, FinishedJobsAreCountedFromTheTimeAsked) {
  const int64_t before = server::now_ms();
  submit();
  submit();
  for (int i = 0; i < 2; ++i) {
    const auto j = store_->claim("w1", 60000, 3);
    ASSERT_TRUE(j);
    ASSERT_TRUE(store_->complete(*j, grade(5)));
  }
  submit();  // waiting, not finished
  const auto f = store_->finished_since(before);
  EXPECT_EQ(f.count, 2);
  EXPECT_GE(f.first_ms, before);
  EXPECT_GE(f.last_ms, f.first_ms);
  EXPECT_EQ(store_->finished_since(f.last_ms + 1).count, 0);
}

TEST_P(QueueTest, TokensExpireAndAreRevoked) {
  store_->add_token("h1", user_, server::now_ms() + 60000);
  store_->add_token("h2", user_, server::now_ms() - 1);
  EXPECT_TRUE(store_->user_of_token("h1", server::now_ms()));
  EXPECT_FALSE(store_->user_of_token("h2", server::now_ms()));
  store_->revoke_token("h1");
  EXPECT_FALSE(store_->user_of_token("h1", server::now_ms()));
}

INSTANTIATE_TEST_SUITE_P(Backends, QueueTest, ::testing::Values("sqlite", "postgresql"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace glgrade::test
