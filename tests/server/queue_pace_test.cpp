// How soon a page asks again about a submission, from the queue's pace: both sides of every
// bound (no pace yet, the 2 s floor, a fifth of the wait, the 15 s ceiling, running, final).
#include <gtest/gtest.h>

#include "queue_pace.h"

namespace glgrade::server {
namespace {

TEST(QueuePace, TooFewOrTooCloseFinishesGiveNoPace) {
  EXPECT_FALSE(jobs_per_second({0, 0, 0}));
  EXPECT_FALSE(jobs_per_second({2, 1000, 5000}));  // two jobs: one interval is not a pace
  EXPECT_FALSE(jobs_per_second({3, 1000, 1400}));  // within half a second
  ASSERT_TRUE(jobs_per_second({3, 1000, 1500}));
}

TEST(QueuePace, ThePaceCountsTheIntervalsBetweenFinishes) {
  // 11 jobs finished over 5 s: 10 intervals, 2 jobs a second.
  EXPECT_DOUBLE_EQ(*jobs_per_second({11, 10000, 15000}), 2.0);
}

TEST(QueuePace, AQueuedSubmissionIsAskedAboutAFifthOfItsWaitBetweenTwoAndFifteenSeconds) {
  EXPECT_EQ(poll_after_ms("queued", std::nullopt), kQueuedPollMs);  // no pace yet
  EXPECT_EQ(poll_after_ms("queued", 3.0), kQueuedPollMs);           // 600 ms: the floor
  EXPECT_EQ(poll_after_ms("queued", 10.0), 2000);
  EXPECT_EQ(poll_after_ms("queued", 11.0), 2200);
  EXPECT_EQ(poll_after_ms("queued", 50.0), 10000);
  EXPECT_EQ(poll_after_ms("queued", 75.0), kLongestPollMs);
  EXPECT_EQ(poll_after_ms("queued", 600.0), kLongestPollMs);  // the ceiling
}

TEST(QueuePace, ARunningSubmissionIsAskedAboutOftenAndAFinishedOneNotAtAll) {
  EXPECT_EQ(poll_after_ms("running", 600.0), kRunningPollMs);
  EXPECT_EQ(poll_after_ms("graded", std::nullopt), 0);
  EXPECT_EQ(poll_after_ms("failed", 5.0), 0);
}

}  // namespace
}  // namespace glgrade::server
