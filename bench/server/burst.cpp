#include "burst.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "service_fixture.h"

namespace glgrade::bench {
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool finished(const std::string& status) {
  return status == "graded" || status == "failed";
}

}  // namespace

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * v.size()));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

BurstResult run_burst(const BurstOptions& o, const std::vector<Submission>& subs,
                      const std::vector<Student>& students) {
  BurstResult r;
  r.outcomes.resize(subs.size());
  std::mutex mu;  // guards the latency vectors and the outcomes' poll fields
  std::atomic<size_t> next{0};
  std::atomic<int> posting{o.posters}, done{0};
  const Clock::time_point t0 = Clock::now();

  auto poster = [&] {
    test::Http http(o.port);
    std::vector<double> lat;
    for (size_t i; (i = next++) < subs.size();) {
      const Student& s = students[i % students.size()];
      http.set_token(s.token);
      const Program& p = subs[i].program;
      const auto a = Clock::now();
      auto res = http.post_parts(
          "/api/v1/submissions",
          {{"assignment", p.assignment, "", "text/plain"}, {"files", p.content, p.name}});
      lat.push_back(std::chrono::duration<double, std::milli>(Clock::now() - a).count());
      std::lock_guard<std::mutex> lock(mu);
      Outcome& out = r.outcomes[i];
      out.post_status = res ? res->status : -1;
      if (res && res->status == 202) {
        out.id = json::parse(res->body).at("id").get<int64_t>();
        out.posted_s = since(t0);
      } else {
        out.post_error = res ? res->body : httplib::to_string(res.error());
        ++done;  // nothing to wait for
      }
    }
    std::lock_guard<std::mutex> lock(mu);
    r.post_ms.insert(r.post_ms.end(), lat.begin(), lat.end());
    r.posted_all_s = std::max(r.posted_all_s, since(t0));
    --posting;
  };

  // Poller q looks after submissions q, q + pollers, ...: each at most once a poll_every_ms,
  // or when the last answer's poll_after_ms says.
  auto poller = [&](int q) {
    test::Http http(o.port);
    std::vector<double> lat;
    std::vector<double> due(subs.size(), 0);
    const double every = o.poll_every_ms / 1000.0;
    while (since(t0) < o.timeout_s) {
      if (posting == 0 && done == static_cast<int>(subs.size())) break;
      bool asked = false;
      for (size_t i = q; i < subs.size(); i += o.pollers) {
        int64_t id;
        {
          std::lock_guard<std::mutex> lock(mu);
          const Outcome& out = r.outcomes[i];
          if (out.id == 0 || out.done_s >= 0) continue;
          id = out.id;
        }
        if (due[i] > since(t0)) continue;
        due[i] = since(t0) + every;
        http.set_token(students[i % students.size()].token);
        const auto a = Clock::now();
        auto res = http.get("/api/v1/submissions/" + std::to_string(id));
        lat.push_back(std::chrono::duration<double, std::milli>(Clock::now() - a).count());
        asked = true;
        if (!res || res->status != 200) continue;
        const json st = json::parse(res->body);
        const std::string status = st.value("status", "");
        // As the result page does: the next look when the server says (docs/api.md).
        if (o.follow_poll_hint && st.contains("poll_after_ms"))
          due[i] = since(t0) + st["poll_after_ms"].get<double>() / 1000.0;
        if (!finished(status)) continue;
        std::lock_guard<std::mutex> lock(mu);
        Outcome& out = r.outcomes[i];
        out.done_s = since(t0);
        out.status = status;
        out.verdict = st["verdict"].is_string() ? st["verdict"].get<std::string>() : "";
        ++done;
      }
      if (!asked) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::lock_guard<std::mutex> lock(mu);
    r.poll_ms.insert(r.poll_ms.end(), lat.begin(), lat.end());
  };

  std::vector<std::thread> threads;
  for (int i = 0; i < o.posters; ++i) threads.emplace_back(poster);
  for (int q = 0; q < o.pollers; ++q) threads.emplace_back(poller, q);
  for (auto& t : threads) t.join();
  r.timed_out = done != static_cast<int>(subs.size());
  for (const Outcome& out : r.outcomes) r.done_all_s = std::max(r.done_all_s, out.done_s);
  if (r.timed_out) r.done_all_s = since(t0);
  return r;
}

}  // namespace glgrade::bench
