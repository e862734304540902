#include "queue_pace.h"

#include <algorithm>
#include <cmath>

namespace glgrade::server {

std::optional<double> jobs_per_second(const Store::Finished& f) {
  const int64_t span = f.last_ms - f.first_ms;
  if (f.count < 3 || span < 500) return std::nullopt;
  return (f.count - 1) * 1000.0 / span;
}

int poll_after_ms(const std::string& status, std::optional<double> eta_s) {
  if (status == "running") return kRunningPollMs;
  if (status != "queued") return 0;
  if (!eta_s) return kQueuedPollMs;
  const double ms = std::round(*eta_s * 1000 / 5);
  return static_cast<int>(std::clamp<double>(ms, kQueuedPollMs, kLongestPollMs));
}

std::optional<double> Pace::jobs_per_second() {
  std::lock_guard<std::mutex> l(mu_);
  const int64_t now = now_ms();
  if (read_ms_ == 0 || now - read_ms_ >= refresh_ms_) {
    rate_ = server::jobs_per_second(store_.finished_since(now - kPaceWindowMs));
    read_ms_ = now;
  }
  return rate_;
}

}  // namespace glgrade::server
