// glgrade-grader: `glgrade grade`, `check`, `bless` and `assignments`. A binary of its own
// because it links the comparison (OpenCV), which `glgrade run` must not pay for at start-up;
// `glgrade` execs it for these commands (main.cpp).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include "harness/grade/check.h"
#include "harness/grade/pipeline.h"
#include "harness/grade/references.h"
#include "run/staging.h"
#include "pool_daemon.h"

namespace fs = std::filesystem;
using namespace glgrade;
using nlohmann::json;

namespace {

// Options every command shares: where the rubrics and the reference cache are, and how programs
// run (sandboxed through the per-user pool daemon by default, as `glgrade run`).
struct Common {
  std::string rubrics = grade::default_rubrics_dir();
  std::string cache;
  bool no_sandbox = false;
  bool no_pool = false;

  void add(CLI::App& app) {
    app.add_option("--rubrics", rubrics, "folder of the course's rubrics")->capture_default_str();
    app.add_option("--cache", cache, "folder of cached reference renders (default: ~/.cache/glgrade)");
    app.add_flag("--no-sandbox", no_sandbox,
                 "run programs without isolation (only for your own code)");
    app.add_flag("--no-pool", no_pool, "do not use or start the per-user pool daemon");
  }

  grade::Environment environment() const {
    grade::Environment env;
    env.cache_dir = cache;
    if (no_sandbox) env.policy.isolation = sandbox::Isolation::unsafe_none;
    const char* pool_env = std::getenv("GLGRADE_POOL");
    const bool pool = !no_pool && !(pool_env && std::string(pool_env) == "off");
    if (pool) {
      env.run_program = [](const run::Options& o) {
        if (auto j = cli::pool::run_in_daemon(o)) return *j;
        json j = run::run(o);
        cli::pool::spawn_daemon(o.policy.isolation);
        return j;
      };
    }
    return env;
  }

  // The sandbox must be usable before a student's program is run: an unusable one is the
  // grader's problem, never a verdict against the program.
  std::string sandbox_missing() const {
    return no_sandbox ? std::string() : sandbox::check_available();
  }
};

int bad(const char* cmd, const std::string& msg) {
  std::fprintf(stderr, "glgrade %s: %s\n", cmd, msg.c_str());
  return 2;
}

int fault(const char* cmd, const std::string& msg) {
  std::fprintf(stderr, "glgrade %s: internal error: %s\n", cmd, msg.c_str());
  return 3;
}

std::optional<grade::Rubric> rubric_or_error(const Common& c, const std::string& id,
                                             const char* cmd, int* status) {
  try {
    auto r = grade::find_rubric(c.rubrics, id);
    if (!r) {
      *status = bad(cmd, "unknown assignment \"" + id.substr(0, 64) +
                             "\" (glgrade assignments lists them)");
    }
    return r;
  } catch (const grade::RubricError& e) {
    *status = bad(cmd, std::string("rubric error: ") + e.what());
    return std::nullopt;
  }
}

int grade_command(int argc, char** argv) {
  CLI::App app{"Grades a submission: runs it over the assignment's scenarios, compares it with the "
               "reference, writes DIR/grade.json, DIR/feedback.md and DIR/evidence/.",
               "glgrade grade"};
  Common common;
  common.add(app);
  std::string id, out = "grade", lang = "ro", format;
  std::vector<std::string> files;
  app.add_option("--assignment,-a", id, "assignment id (glgrade assignments)")->required();
  app.add_option("files", files, "the submission's files")->required();
  app.add_option("--out,-o", out, "output folder")->capture_default_str();
  app.add_option("--lang", lang, "language of feedback.md: ro or en")
      ->check(CLI::IsMember({"ro", "en"}))
      ->capture_default_str();
  app.add_option("--format", format, "also write results.json in Gradescope's schema")
      ->check(CLI::IsMember({"gradescope"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  int status = 0;
  auto rubric = rubric_or_error(common, id, "grade", &status);
  if (!rubric) return status;
  const grade::Lang l = grade::lang_from_string(lang);
  try {
    grade::check_submission(*rubric, files);
  } catch (const run::InputError& e) {
    return bad("grade", e.what());
  }
  // The probe (~30 ms) runs beside the grade; a sandbox that cannot be set up makes the runs
  // internal errors anyway, and the grade is refused below.
  if (!common.no_sandbox) sandbox::start_availability_probe();
  try {
    const grade::Graded g =
        grade::grade_submission(*rubric, files, out, l, common.environment());
    if (std::string missing = common.sandbox_missing(); !missing.empty())
      return fault("grade", "refusing to run untrusted code: the sandbox cannot be set up here (" +
                                missing + "); --no-sandbox only for your own program");
    if (format == "gradescope") {
      std::ofstream rj(out + "/results.json");
      rj << grade::gradescope_results(json(g.grade_json), l).dump(2) << "\n";
    }
    std::fprintf(stderr, "glgrade grade: %s %s/%s (%s); %s/grade.json, %s/feedback.md\n",
                 rubric->id.c_str(), grade::num(g.result.score, grade::Lang::en).c_str(),
                 grade::num(g.result.max_score, grade::Lang::en).c_str(), g.result.verdict.c_str(),
                 out.c_str(), out.c_str());
    if (g.result.verdict == "internal_error")
      return fault("grade", g.result.verdict_text.en);
    return 0;
  } catch (const run::InputError& e) {
    return bad("grade", e.what());
  } catch (const std::exception& e) {
    return fault("grade", e.what());
  }
}

std::vector<grade::Rubric> selected(const Common& c, const std::vector<std::string>& ids,
                                    const char* cmd, int* status) {
  std::vector<grade::Rubric> out;
  try {
    if (ids.empty()) return grade::load_all(c.rubrics);
    for (const std::string& id : ids) {
      auto r = grade::find_rubric(c.rubrics, id);
      if (!r) {
        *status = bad(cmd, "unknown assignment \"" + id.substr(0, 64) + "\"");
        return {};
      }
      out.push_back(std::move(*r));
    }
  } catch (const grade::RubricError& e) {
    *status = bad(cmd, std::string("rubric error: ") + e.what());
    return {};
  }
  return out;
}

int check_command(int argc, char** argv) {
  CLI::App app{"Checks assignments: each reference runs to the end, gets full marks, draws its "
               "golden frames twice; correct variants get full marks, buggy ones lose what they "
               "name. One line per assignment; exit 1 if any fails.",
               "glgrade check"};
  Common common;
  common.add(app);
  std::vector<std::string> ids;
  std::string work;
  int jobs = 1;
  app.add_option("ids", ids, "assignments (default: all)");
  app.add_option("--work", work, "folder for the runs (default: a temporary one, removed)");
  app.add_option("--jobs,-j", jobs, "assignments checked at once")->check(CLI::Range(1, 16));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  int status = 0;
  std::vector<grade::Rubric> rubrics = selected(common, ids, "check", &status);
  if (status) return status;
  if (std::string missing = common.sandbox_missing(); !missing.empty())
    return fault("check", "the sandbox cannot be set up here (" + missing + ")");
  const bool own_work = work.empty();
  if (own_work) work = run::make_work_dir();
  const grade::Environment env = common.environment();
  std::vector<grade::CheckReport> reports(rubrics.size());
  std::atomic<std::size_t> next{0};
  std::mutex print;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::size_t i; (i = next++) < rubrics.size();) {
      const std::string dir = work + "/" + std::to_string(i);
      reports[i] = grade::check_rubric(rubrics[i], env, dir);
      std::lock_guard<std::mutex> lock(print);
      const grade::CheckReport& r = reports[i];
      std::printf("%-4s %-22s %d variant(s), %.1f s\n", r.ok() ? "ok" : "FAIL", r.id.c_str(),
                  r.variants, r.seconds);
      for (const std::string& p : r.problems) std::printf("       %s\n", p.c_str());
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < jobs; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  int failed = 0;
  for (const auto& r : reports) failed += !r.ok();
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%zu assignment(s) checked in %.1f s: %d failed\n", reports.size(), secs, failed);
  if (own_work) {
    std::error_code ec;
    fs::remove_all(work, ec);
  }
  return failed ? 1 : 0;
}

int bless_command(int argc, char** argv) {
  CLI::App app{"Runs each reference afresh and rewrites its golden frame hashes "
               "(rubrics/labNN/APP.golden.json), printing what changed. Look at the frames first.",
               "glgrade bless"};
  Common common;
  common.add(app);
  std::vector<std::string> ids;
  app.add_option("ids", ids, "assignments")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  int status = 0;
  std::vector<grade::Rubric> rubrics = selected(common, ids, "bless", &status);
  if (status) return status;
  const grade::Environment env = common.environment();
  for (const grade::Rubric& r : rubrics) {
    try {
      grade::BlessReport rep = grade::bless(r, env);
      std::printf("%s: %zu change(s); frames in %s\n", r.id.c_str(), rep.changes.size(),
                  rep.frames_dir.c_str());
      for (const std::string& c : rep.changes) std::printf("  %s\n", c.c_str());
    } catch (const std::exception& e) {
      return fault("bless", r.id + ": " + e.what());
    }
  }
  return 0;
}

int assignments_command(int argc, char** argv) {
  CLI::App app{"Lists every assignment id with its title.", "glgrade assignments"};
  Common common;
  common.add(app);
  std::string lang = "en";
  bool as_json = false;
  app.add_option("--lang", lang, "ro or en")->check(CLI::IsMember({"ro", "en"}))->capture_default_str();
  app.add_flag("--json", as_json, "as JSON");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::vector<grade::Rubric> all;
  try {
    all = grade::load_all(common.rubrics);
  } catch (const grade::RubricError& e) {
    return bad("assignments", std::string("rubric error: ") + e.what());
  }
  const grade::Lang l = grade::lang_from_string(lang);
  if (as_json) {
    json out = json::array();
    for (const auto& r : all)
      out.push_back({{"id", r.id}, {"lab", r.lab}, {"title", {{"ro", r.title.ro}, {"en", r.title.en}}},
                     {"points", r.points}, {"kind", r.kind}, {"files", r.expected_files}});
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (const auto& r : all) {
    const auto dash = r.id.find('-');
    const std::string variant =
        dash == std::string::npos ? ""
                                  : (l == grade::Lang::ro ? "  (variantă predată separat)"
                                                          : "  (a variant handed in separately)");
    std::printf("%-22s %s%s\n", r.id.c_str(), r.title.in(l).c_str(), variant.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs("usage: glgrade-grader grade|check|bless|assignments ...\n", stderr);
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "grade") return grade_command(argc - 1, argv + 1);
  if (cmd == "check") return check_command(argc - 1, argv + 1);
  if (cmd == "bless") return bless_command(argc - 1, argv + 1);
  if (cmd == "assignments") return assignments_command(argc - 1, argv + 1);
  std::fprintf(stderr, "glgrade-grader: unknown command \"%s\"\n", cmd.c_str());
  return 2;
}
