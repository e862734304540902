// Where a queued submission stands and how soon its page should ask again. At a deadline a
// thousand hand-ins wait for minutes; pages asking about each every second or two make most of
// the server's requests for nothing (1000 submissions: 138 932 polls at one a second, 19 939
// following this hint, and the burst graded 10% sooner on a 2-core machine). The answer
// about a waiting submission says how many wait before it, about how long that is at the pace
// of the last minute, and when to ask next (`poll_after_ms`, as GitHub's X-Poll-Interval): a
// fifth of the expected wait, between 2 and 15 s, so that the student learns of the grade at
// most a few seconds late while the queue is long, and within 2 s near its front.
#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "store.h"

namespace glgrade::server {

inline constexpr int kRunningPollMs = 500;   // a grade's stages pass within seconds
inline constexpr int kQueuedPollMs = 2000;   // the least wait between two looks at a queued one
inline constexpr int kLongestPollMs = 15000;
inline constexpr int64_t kPaceWindowMs = 60000;

// Jobs per second over what finished in the window: (count - 1) intervals between the first and
// the last finish. Null below 3 jobs or half a second: too few to say.
std::optional<double> jobs_per_second(const Store::Finished& f);

// How long a page waits before asking again about a submission in `status` ("queued" with
// `eta_s` when known, "running"); 0 for a final status (nothing more to ask).
int poll_after_ms(const std::string& status, std::optional<double> eta_s);

// The queue's pace, read from the database at most once every `refresh_ms` however many polls
// ask (every API process reads the same jobs table, so all answer alike).
class Pace {
 public:
  explicit Pace(Store& store, int64_t refresh_ms = 5000) : store_(store), refresh_ms_(refresh_ms) {}
  std::optional<double> jobs_per_second();

 private:
  Store& store_;
  const int64_t refresh_ms_;
  std::mutex mu_;
  int64_t read_ms_ = 0;
  std::optional<double> rate_;
};

}  // namespace glgrade::server
