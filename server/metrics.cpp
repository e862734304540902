#include "metrics.h"

#include <sstream>

#include "store.h"

namespace glgrade::server {

void Metrics::observe_grading(double s) {
  std::lock_guard<std::mutex> lock(mu_);
  for (size_t i = 0; i < kBuckets.size(); ++i)
    if (s <= kBuckets[i]) ++buckets_[i];
  ++count_;
  sum_ += s;
}

void Metrics::count_http(int status) {
  std::lock_guard<std::mutex> lock(mu_);
  ++http_[status / 100];
}

namespace {
std::string label(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}
}  // namespace

std::string Metrics::render(Store& store) {
  std::ostringstream o;
  o << "# HELP glgrade_queue_depth Grading jobs by state.\n# TYPE glgrade_queue_depth gauge\n";
  for (const auto& [state, n] : store.jobs_by_state())
    o << "glgrade_queue_depth{state=\"" << label(state) << "\"} " << n << "\n";
  o << "# HELP glgrade_submissions_total Submissions by the verdict of their grade (or status).\n"
       "# TYPE glgrade_submissions_total gauge\n";
  for (const auto& [verdict, n] : store.submissions_by_verdict())
    o << "glgrade_submissions_total{verdict=\"" << label(verdict) << "\"} " << n << "\n";
  {
    std::lock_guard<std::mutex> lock(mu_);
    o << "# HELP glgrade_grading_seconds Time to grade one submission in this process.\n"
         "# TYPE glgrade_grading_seconds histogram\n";
    for (size_t i = 0; i < kBuckets.size(); ++i)
      o << "glgrade_grading_seconds_bucket{le=\"" << kBuckets[i] << "\"} " << buckets_[i] << "\n";
    o << "glgrade_grading_seconds_bucket{le=\"+Inf\"} " << count_ << "\n";
    o << "glgrade_grading_seconds_sum " << sum_ << "\nglgrade_grading_seconds_count " << count_
      << "\n";
    o << "# HELP glgrade_http_requests_total HTTP answers of this process by status class.\n"
         "# TYPE glgrade_http_requests_total counter\n";
    for (const auto& [cls, n] : http_)
      o << "glgrade_http_requests_total{code=\"" << cls << "xx\"} " << n << "\n";
  }
  o << "# HELP glgrade_workers Grading workers in this process.\n# TYPE glgrade_workers gauge\n"
    << "glgrade_workers " << workers.load() << "\n"
    << "# HELP glgrade_workers_busy Workers grading now.\n# TYPE glgrade_workers_busy gauge\n"
    << "glgrade_workers_busy " << workers_busy.load() << "\n"
    << "# HELP glgrade_pool_warm_runners Runners started ahead (the workers' served boxes), "
       "waiting for a program.\n"
       "# TYPE glgrade_pool_warm_runners gauge\n"
    << "glgrade_pool_warm_runners " << pool_warm.load() << "\n"
    << "# HELP glgrade_grades_reused_total Identical resubmissions given an earlier grade.\n"
       "# TYPE glgrade_grades_reused_total counter\n"
    << "glgrade_grades_reused_total " << reused.load() << "\n"
    << "# HELP glgrade_leases_lost_total Grades thrown away: another worker held the job by then.\n"
       "# TYPE glgrade_leases_lost_total counter\n"
    << "glgrade_leases_lost_total " << lost_leases.load() << "\n";
  return o.str();
}

}  // namespace glgrade::server
