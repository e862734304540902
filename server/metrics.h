// Figures for /metrics (Prometheus text format). What only this process knows (grading times,
// HTTP answers, workers) is kept here; the queue and the verdicts come from the store, so every
// API process reports the same for them.
#pragma once

#include <array>
#include <atomic>
#include <map>
#include <mutex>
#include <string>

namespace glgrade::server {

class Store;

class Metrics {
 public:
  void observe_grading(double seconds);
  void count_http(int status);
  std::atomic<int> workers{0}, workers_busy{0}, pool_warm{0};
  std::atomic<long> graded{0}, reused{0}, lost_leases{0};

  std::string render(Store& store);

 private:
  static constexpr std::array<double, 10> kBuckets = {0.25, 0.5, 1, 2, 3, 5, 10, 20, 30, 60};
  std::mutex mu_;
  std::array<long, kBuckets.size()> buckets_{};
  long count_ = 0;
  double sum_ = 0;
  std::map<int, long> http_;  // by status class: 2, 3, 4, 5
};

}  // namespace glgrade::server
