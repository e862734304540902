// The service under a deadline burst (issue 12, "Speed and load"): starts `glgrade serve` (and,
// for PostgreSQL, `glgrade worker` processes) as the tests do, hands in a burst of real lab
// programs from many students, polls their status, and reports the time until all are graded,
// the API's latency percentiles while the workers are busy, whether any submission was lost or
// graded twice (by the API and in the database), and the server's idle memory.
// Run through bench/server/bench_server.sh; see bench/README.md.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "burst.h"
#include "corpus.h"
#include "db.h"
#include "service_fixture.h"
#include "temp_postgres.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace glgrade;

namespace {

struct Options {
  bench::BurstShape shape;
  bench::BurstOptions burst;
  int workers = 2;       // per process
  int worker_procs = 0;  // 0: the workers are serve's own; else that many `glgrade worker`
  std::string db = "sqlite";
  std::string cache;  // a reference cache kept between runs ("" = the run's own, cold)
  double idle_s = 5;  // settle time before the idle memory is read
  std::vector<std::string> serve_args;  // more options of every serve and worker process
  int slot_base = 500;  // sandbox slots clear of the test suites' (a shared machine)
  std::string label;
  std::string keep;  // a copy of serve's data folder, for a look at its database afterwards
};

std::string loadavg() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

long status_kib(pid_t pid, const std::string& key) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + ":", 0) == 0) return std::stol(line.substr(key.size() + 1));
  return 0;
}

// The RSS of `root` and of every process below it (the warm runners), in KiB.
long tree_rss_kib(pid_t root) {
  std::map<pid_t, pid_t> parent;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string n = e.path().filename().string();
    if (n.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string stat;
    std::getline(in, stat);
    const size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    char state;
    pid_t ppid;
    if (rest >> state >> ppid) parent[std::stoi(n)] = ppid;
  }
  long sum = 0;
  for (const auto& [pid, _] : parent) {
    for (pid_t p = pid; p > 1; p = parent.count(p) ? parent[p] : 0)
      if (p == root) {
        sum += status_kib(pid, "VmRSS");
        break;
      }
  }
  return sum;
}

double metric(const std::string& text, const std::string& name) {
  const std::regex re("^" + name + " ([0-9.e+-]+)$", std::regex::multiline);
  std::smatch m;
  return std::regex_search(text, m, re) ? std::stod(m[1]) : 0;
}

std::vector<bench::Student> make_students(test::Http& admin, int port, int count) {
  std::vector<bench::Student> out;
  for (int from = 0; from < count; from += 50) {  // a roster hashes every password: in chunks
    std::string csv = "username,display_name\n";
    for (int i = from; i < std::min(count, from + 50); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "bench.s%04d", i);
      csv += std::string(name) + ",Student " + std::to_string(i) + "\n";
    }
    auto r = admin.post_raw("/api/v1/courses/sgc/roster", csv, "text/csv");
    if (!r || r->status != 200)
      throw std::runtime_error("roster import failed: " + (r ? r->body : "no answer"));
    const size_t before = out.size();
    const json answer = json::parse(r->body);
    for (const json& c : answer.at("created")) out.push_back({c.at("username"), c.at("password")});
    if (out.size() - before != static_cast<size_t>(std::min(50, count - from)))
      throw std::runtime_error("the roster made other accounts than asked: " + r->body);
  }
  // Log-ins verify Argon2id hashes: two at a time, as many as there are cores.
  std::vector<std::thread> t;
  for (int k = 0; k < 2; ++k)
    t.emplace_back([&, k] {
      test::Http h(port);
      for (size_t i = k; i < out.size(); i += 2) {
        h.login(out[i].username, out[i].token);  // the made password, then the token
        out[i].token = h.token();
      }
    });
  for (auto& th : t) th.join();
  return out;
}

void print_latency(const char* what, const std::vector<double>& v) {
  std::printf("  %-22s n %6zu  p50 %7.2f  p90 %7.2f  p99 %7.2f  max %7.2f ms\n", what, v.size(),
              bench::quantile(v, 0.5), bench::quantile(v, 0.9), bench::quantile(v, 0.99),
              bench::quantile(v, 1.0));
}

// Every accepted submission listed once by the API, and graded. Prints what it found; false
// when something was lost or listed twice.
bool check_api(test::Http& admin, const bench::BurstResult& r,
               const std::vector<bench::Submission>& subs) {
  std::set<std::string> assignments;
  for (const auto& s : subs) assignments.insert(s.program.assignment);
  std::map<int64_t, int> listed;
  std::map<int64_t, std::string> listed_status;
  for (const std::string& a : assignments) {
    auto res = admin.get("/api/v1/courses/sgc/assignments/" + a + "/submissions");
    if (!res || res->status != 200) throw std::runtime_error("cannot list " + a);
    json list = json::parse(res->body);
    if (list.is_object()) list = list.at("submissions");
    for (const json& s : list) {
      ++listed[s.at("id").get<int64_t>()];
      listed_status[s.at("id").get<int64_t>()] = s.value("status", "");
    }
  }
  int accepted = 0, missing = 0, twice = 0, ungraded = 0;
  for (const auto& o : r.outcomes) {
    if (o.id == 0) continue;
    ++accepted;
    if (!listed.count(o.id))
      ++missing;
    else if (listed[o.id] > 1)
      ++twice;
    else if (listed_status[o.id] != "graded")
      ++ungraded;
  }
  std::printf(
      "  check (API): accepted %d, listed %zu, missing %d, listed twice %d, not graded %d\n",
      accepted, listed.size(), missing, twice, ungraded);
  return missing == 0 && twice == 0 && ungraded == 0;
}

// In the database: as many submissions as were accepted, each with one job, done, and one grade.
bool check_db(server::Db& db, const bench::BurstResult& r) {
  int64_t accepted = 0;
  for (const auto& o : r.outcomes) accepted += o.id != 0;
  const auto one = [&](const char* sql) { return db.query(sql).at(0).i64(0); };
  const int64_t rows = one("SELECT COUNT(*) FROM submissions");
  const int64_t multi_grade =
      one("SELECT COUNT(*) FROM (SELECT submission_id FROM grades GROUP BY submission_id"
          " HAVING COUNT(*) > 1) x");
  const int64_t multi_job =
      one("SELECT COUNT(*) FROM (SELECT submission_id FROM jobs GROUP BY submission_id"
          " HAVING COUNT(*) > 1) x");
  const int64_t retried = one("SELECT COUNT(*) FROM jobs WHERE attempts > 1");
  const int64_t not_done = one("SELECT COUNT(*) FROM jobs WHERE state <> 'done'");
  const int64_t reused = one("SELECT COUNT(*) FROM grades WHERE outputs_job <> job_id");
  std::printf(
      "  check (DB):  submissions %lld, with >1 grade %lld, with >1 job %lld, jobs retried %lld,"
      " jobs not done %lld, grades reused %lld\n",
      static_cast<long long>(rows), static_cast<long long>(multi_grade),
      static_cast<long long>(multi_job), static_cast<long long>(retried),
      static_cast<long long>(not_done), static_cast<long long>(reused));
  for (const server::Row& j :
       db.query("SELECT id, attempts, error FROM jobs WHERE attempts > 1 ORDER BY id LIMIT 5"))
    std::printf("    retried job %s (%s attempts): %s\n", j.str(0).c_str(), j.str(1).c_str(),
                j.str(2).substr(0, 200).c_str());
  // Where a grade's time goes (the pipeline's own timing.json of every grade made).
  std::map<std::string, std::vector<double>> split;
  for (const server::Row& t : db.query("SELECT data FROM outputs WHERE name = 'timing.json'")) {
    const json timing = json::parse(t.str(0));
    for (const auto& [k, v] : timing.items())
      if (v.is_number()) split[k].push_back(v.get<double>());
  }
  if (!split.empty()) {
    std::printf("  grade time split, median ms over %zu grades:", split.begin()->second.size());
    for (const auto& [k, v] : split) std::printf(" %s %.0f", k.c_str(), bench::quantile(v, 0.5));
    std::printf("\n");
  }
  // Does a long burst slow as it goes (a growing database, the polls of more waiting)? Each
  // fifth of the jobs by finish: how long it took, and its grades' median pipeline time.
  const std::vector<server::Row> done =
      db.query("SELECT j.finished_ms, o.data FROM jobs j JOIN outputs o ON o.job_id = j.id"
               " AND o.name = 'timing.json' ORDER BY j.finished_ms");
  if (done.size() >= 50) {
    std::printf("  by fifth of the jobs finished (s taken, median total_ms):");
    int64_t from = done.front().i64(0);
    for (size_t f = 0; f < 5; ++f) {
      const size_t a = done.size() * f / 5, b = done.size() * (f + 1) / 5;
      std::vector<double> total;
      for (size_t i = a; i < b; ++i)
        total.push_back(json::parse(done[i].str(1)).value("total_ms", 0.0));
      const int64_t to = done[b - 1].i64(0);
      std::printf(" %.1f/%.0f", (to - from) / 1000.0, bench::quantile(total, 0.5));
      from = to;
    }
    std::printf("\n");
  }
  return rows == accepted && multi_grade == 0 && multi_job == 0 && not_done == 0;
}

std::string make_data_dir(const std::string& base, const std::string& name,
                          const std::string& cache) {
  const std::string d = base + "/" + name;
  fs::create_directories(d);
  if (!cache.empty()) {
    fs::create_directories(cache);
    fs::create_directory_symlink(fs::absolute(cache), d + "/cache");
  }
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"glgrade serve under a deadline burst of lab submissions"};
  app.add_option("-n,--submissions", o.shape.n, "submissions in the burst")->capture_default_str();
  app.add_option("--workers", o.workers, "grading workers per process")->capture_default_str();
  app.add_option("--worker-procs", o.worker_procs,
                 "0: serve's own workers; N: serve without workers and N `glgrade worker`")
      ->capture_default_str();
  app.add_option("--db", o.db, "sqlite or postgresql (a PostgreSQL of the bench's own)")
      ->check(CLI::IsMember({"sqlite", "postgresql"}))
      ->capture_default_str();
  app.add_flag("--identical", o.shape.identical, "every submission the same file");
  app.add_flag("--references", o.shape.references, "each assignment's reference once");
  app.add_option("--compile-errors", o.shape.compile_errors)->capture_default_str();
  app.add_option("--loops", o.shape.loops)->capture_default_str();
  app.add_option("--crashes", o.shape.crashes)->capture_default_str();
  app.add_option("--seed", o.shape.seed)->capture_default_str();
  app.add_option("--posters", o.burst.posters, "concurrent POSTs")->capture_default_str();
  app.add_option("--pollers", o.burst.pollers, "polling threads")->capture_default_str();
  app.add_option("--poll-ms", o.burst.poll_every_ms,
                 "each submission's status this often when its last answer has no poll_after_ms")
      ->capture_default_str();
  bool fixed_poll = false;
  app.add_flag("--fixed-poll", fixed_poll,
               "ignore the answers' poll_after_ms: every status once a --poll-ms");
  app.add_option("--timeout", o.burst.timeout_s, "seconds to wait for all grades")
      ->capture_default_str();
  app.add_option("--cache", o.cache, "reference renders kept between runs");
  app.add_option("--idle", o.idle_s, "seconds idle before the memory is read")
      ->capture_default_str();
  app.add_option("--slot-base", o.slot_base, "first sandbox slot (UID 61000 + slot)")
      ->capture_default_str();
  app.add_option("--label", o.label);
  app.add_option("--keep", o.keep, "copy serve's data folder (its database) here at the end");
  app.add_option("--server-arg", o.serve_args, "an option for glgrade serve/worker (repeatable)")
      ->allow_extra_args(false);
  CLI11_PARSE(app, argc, argv);
  o.burst.follow_poll_hint = !fixed_poll;
  if (o.db == "sqlite" && o.worker_procs > 0) {
    std::fprintf(stderr, "--worker-procs needs --db postgresql\n");
    return 2;
  }

  const std::string tmp = test::temp_dir("bench-server");
  int rc = 0;
  try {
    const std::string url = o.db == "postgresql" ? test::fresh_db("postgresql") : "";
    const std::string data = make_data_dir(tmp, "serve", o.cache);
    std::vector<std::string> args = {"serve",
                                     "--listen",
                                     "127.0.0.1:0",
                                     "--data",
                                     data,
                                     "--workers",
                                     std::to_string(o.worker_procs > 0 ? 0 : o.workers),
                                     "--slot-base",
                                     std::to_string(o.slot_base)};
    if (!url.empty()) args.insert(args.end(), {"--db", url});
    args.insert(args.end(), o.serve_args.begin(), o.serve_args.end());
    test::ChildProcess serve(args);
    std::vector<std::unique_ptr<test::ChildProcess>> workers;
    for (int k = 0; k < o.worker_procs; ++k) {
      std::vector<std::string> wargs = {"worker",
                                        "--db",
                                        url,
                                        "--data",
                                        make_data_dir(tmp, "worker" + std::to_string(k), o.cache),
                                        "--workers",
                                        std::to_string(o.workers),
                                        "--slot-base",
                                        std::to_string(o.slot_base + (k + 1) * 64)};
      wargs.insert(wargs.end(), o.serve_args.begin(), o.serve_args.end());
      workers.push_back(std::make_unique<test::ChildProcess>(wargs));
    }
    o.burst.port = serve.port();
    test::Http admin(serve.port());
    admin.login("admin", test::kAdminPassword);

    // Idle: started, its runners warm, nothing to do.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (o.worker_procs == 0 && std::chrono::steady_clock::now() < until) {
      auto m = admin.get("/metrics");
      if (m && metric(m->body, "glgrade_pool_warm_runners") >= o.workers) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(o.idle_s));
    const long idle_rss = status_kib(serve.pid(), "VmRSS");
    const long idle_tree = tree_rss_kib(serve.pid());

    const std::vector<bench::Program> programs = bench::load_programs(test::source_path("rubrics"));
    const std::vector<bench::Submission> subs = bench::make_burst(programs, o.shape);
    o.shape.n = static_cast<int>(subs.size());
    const int nstudents = std::max(1, (o.shape.n + 4) / 5);  // 5 each: the default burst limit
    const std::vector<bench::Student> students = make_students(admin, serve.port(), nstudents);

    const std::string load_before = loadavg();
    const bench::BurstResult r = bench::run_burst(o.burst, subs, students);
    const std::string load_after = loadavg();
    const long busy_hwm = status_kib(serve.pid(), "VmHWM");
    std::string metrics_text;
    if (auto m = admin.get("/metrics")) metrics_text = m->body;

    std::map<std::string, std::map<std::string, int>> verdicts;  // kind -> verdict -> count
    std::map<int, int> refused;
    for (size_t i = 0; i < subs.size(); ++i) {
      const auto& out = r.outcomes[i];
      if (out.id == 0) {
        ++refused[out.post_status];
        continue;
      }
      verdicts[bench::kind_name(subs[i].kind)][out.status == "graded" ? out.verdict
                                               : out.status.empty()   ? "(pending)"
                                                                      : out.status]++;
    }
    std::printf("== %s: %d submissions (%s), %s, %d worker(s) x %d process(es)%s\n",
                o.label.c_str(), o.shape.n,
                o.shape.identical    ? "identical"
                : o.shape.references ? "each reference once"
                                     : "distinct",
                o.db.c_str(), o.workers, std::max(1, o.worker_procs),
                o.worker_procs ? " (glgrade worker)" : " (in serve)");
    std::printf("  load average: before %s, after %s; %u cores online\n", load_before.c_str(),
                load_after.c_str(), std::thread::hardware_concurrency());
    std::printf("  polled %s\n", o.burst.follow_poll_hint
                                      ? "when each answer's poll_after_ms said (as the page)"
                                      : ("every " + std::to_string(o.burst.poll_every_ms) +
                                         " ms, hints ignored")
                                            .c_str());
    std::printf("  all posted after %.2f s; all graded after %.1f s%s; %.2f submissions/s\n",
                r.posted_all_s, r.done_all_s, r.timed_out ? " (TIMED OUT)" : "",
                o.shape.n / r.done_all_s);
    print_latency("POST /submissions", r.post_ms);
    print_latency("GET status (polls)", r.poll_ms);
    for (const auto& [code, n] : refused) std::printf("  refused with %d: %d\n", code, n);
    for (const auto& [kind, by] : verdicts) {
      std::printf("  %-14s", kind.c_str());
      for (const auto& [v, n] : by) std::printf(" %s %d", v.c_str(), n);
      std::printf("\n");
    }
    // A program handed in as it is should run to its end: say why the first few did not.
    int shown = 0;
    for (size_t i = 0; i < subs.size() && shown < 5; ++i) {
      const auto& out = r.outcomes[i];
      if (subs[i].kind != bench::Kind::as_is || out.id == 0 || out.verdict == "ok") continue;
      ++shown;
      std::string why;
      if (auto g = admin.get("/api/v1/submissions/" + std::to_string(out.id) + "/grade");
          g && g->status == 200) {
        const json grade = json::parse(g->body);
        why = grade.value("verdict_text", "") + " " + grade.value("diagnostics", json()).dump();
      }
      std::printf("  not ok as handed in: #%lld %s: %s %s\n", static_cast<long long>(out.id),
                  subs[i].program.source.c_str(), out.verdict.c_str(), why.substr(0, 300).c_str());
    }
    if (const double n = metric(metrics_text, "glgrade_grading_seconds_count"); n > 0)
      std::printf("  grading time per job (serve's workers): mean %.3f s over %.0f jobs\n",
                  metric(metrics_text, "glgrade_grading_seconds_sum") / n, n);
    std::printf(
        "  memory of serve: idle RSS %.1f MiB (with its runner processes %.1f MiB), peak %.1f "
        "MiB\n",
        idle_rss / 1024.0, idle_tree / 1024.0, busy_hwm / 1024.0);

    const bool api_ok = check_api(admin, r, subs);
    for (auto& w : workers) w->terminate_and_wait();
    const int serve_exit = serve.terminate_and_wait();
    std::unique_ptr<server::Db> db =
        url.empty() ? server::open_sqlite(data + "/glgrade.db", 1) : server::open_postgres(url, 1);
    const bool ok = check_db(*db, r) && api_ok;
    if (serve_exit != 0) std::printf("  serve exited with %d on SIGTERM\n", serve_exit);
    rc = ok && !r.timed_out && refused.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_server: %s\n", e.what());
    rc = 2;
  }
  std::error_code ec;
  if (!o.keep.empty()) {
    fs::remove_all(o.keep, ec);
    fs::copy(tmp + "/serve", o.keep, fs::copy_options::recursive | fs::copy_options::copy_symlinks,
             ec);
    if (ec) std::fprintf(stderr, "bench_server: --keep %s: %s\n", o.keep.c_str(), ec.message().c_str());
  }
  fs::remove_all(tmp, ec);
  return rc;
}
