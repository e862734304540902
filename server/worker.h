// Grading workers: threads that claim jobs from the store's queue, grade them with the grading
// pipeline (harness/grade/pipeline.h) in sandboxed children, and write the grade back. Each
// worker keeps a served box (run::RunnerPool, Serving::served; sandbox/served.h) started from
// its own thread, which the box dies with: its runner forks a child for each run of every grade,
// one after the other. The lease of the job in hand is renewed every third of its length; a worker
// that loses it (it was too slow, another took the job) throws its grade away.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "catalog.h"
#include "config.h"
#include "metrics.h"
#include "store.h"

namespace glgrade::server {

class Workers {
 public:
  Workers(const Config& config, Store& store, Catalog& catalog, Metrics& metrics);
  ~Workers();  // stop()

  void start();
  // Asks every worker to stop: a job in hand is finished if that takes at most `grace`, else
  // given back to the queue; returns when every thread has ended.
  void stop(std::chrono::milliseconds grace = std::chrono::seconds(8));
  void wake();  // a job was added: an idle worker looks now instead of at its next poll
  int count() const { return static_cast<int>(threads_.size()); }

 private:
  void loop(int index);
  void grade_job(int index, const Job& job, void* pool);

  const Config& config_;
  Store& store_;
  Catalog& catalog_;
  Metrics& metrics_;
  std::string id_;  // host:pid, the prefix of each worker's lease name
  std::string shader_db_;  // run::shader_db_folder of the cache, "" for none
  std::vector<std::thread> threads_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stopping_ = false;
  std::vector<std::optional<Job>> in_hand_;  // by worker, under mu_
  long wakes_ = 0;
};

}  // namespace glgrade::server
