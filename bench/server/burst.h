// The burst itself: poster threads hand in every submission as fast as the API takes them, each
// as its own student; poller threads meanwhile ask for each accepted submission's status about
// when the last answer's poll_after_ms says (as the pages do; else once a `poll_ms`) until it is
// graded or failed. Every request's latency is kept for the percentiles.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "corpus.h"

namespace glgrade::bench {

struct Student {
  std::string username, token;
};

struct Outcome {
  int post_status = 0;  // 202 when accepted
  std::string post_error;
  int64_t id = 0;
  double posted_s = -1;  // seconds since the burst began: the 202's arrival
  double done_s = -1;    // when a poll first saw it graded or failed
  std::string status, verdict;
};

struct BurstResult {
  std::vector<Outcome> outcomes;  // one per submission, in order
  std::vector<double> post_ms;    // latency of every POST
  std::vector<double> poll_ms;    // latency of every status poll
  double posted_all_s = 0;        // the last POST's answer
  double done_all_s = 0;          // the last submission seen done (or the timeout)
  bool timed_out = false;
};

struct BurstOptions {
  int port = 0;
  int posters = 8;
  int pollers = 4;
  int poll_every_ms = 1000;     // when an answer says nothing (or follow_poll_hint is off)
  bool follow_poll_hint = true;  // wait an answer's poll_after_ms, as the result page does
  double timeout_s = 1800;
};

// Submission i is handed in by students[i % students.size()].
BurstResult run_burst(const BurstOptions& o, const std::vector<Submission>& subs,
                      const std::vector<Student>& students);

// The q-quantile (0..1) of `v` by nearest rank; 0 for an empty vector.
double quantile(std::vector<double> v, double q);

}  // namespace glgrade::bench
