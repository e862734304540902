#include "worker.h"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "auth.h"
#include "common/read_file.h"
#include "harness/grade/pipeline.h"
#include "harness/grade/references.h"
#include "run/pool.h"
#include "run/shader_db.h"
#include "sandbox/upload.h"

namespace glgrade::server {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// What a grade keeps besides grade.json: the evidence, each run's frames and run.json.
std::vector<NamedBytes> outputs_of(const std::string& out_dir) {
  std::vector<NamedBytes> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(out_dir, ec); !ec && it != fs::end(it); ++it) {
    if (!it->is_regular_file()) continue;
    const std::string rel = fs::relative(it->path(), out_dir).string();
    if (rel == "grade.json" || rel == "feedback.md") continue;  // made again from grade_json
    const std::string ext = it->path().extension().string();
    if (ext != ".png" && ext != ".json") continue;
    out.push_back({rel, glgrade::read_file(it->path().string(), kMaxKeptFileBytes)});
  }
  return out;
}

std::string hostname() {
  char h[256] = {0};
  ::gethostname(h, sizeof h - 1);
  return h;
}

}  // namespace

Workers::Workers(const Config& config, Store& store, Catalog& catalog, Metrics& metrics)
    : config_(config), store_(store), catalog_(catalog), metrics_(metrics) {
  id_ = hostname() + ":" + std::to_string(::getpid()) + ":" + auth::new_token().substr(0, 6);
  if (!config_.no_shader_cache && !config_.no_sandbox && config_.workers > 0) {
    std::string why;
    shader_db_ = run::shader_db_folder(config_.cache(), &why);
    if (shader_db_.empty())
      std::fprintf(stderr, "glgrade: no shader cache (%s): every run compiles its shaders\n",
                   why.c_str());
  }
}

Workers::~Workers() {
  stop();
}

void Workers::start() {
  in_hand_.resize(config_.workers);
  for (int i = 0; i < config_.workers; ++i) threads_.emplace_back([this, i] { loop(i); });
  metrics_.workers = config_.workers;
}

void Workers::wake() {
  std::lock_guard<std::mutex> lock(mu_);
  ++wakes_;
  cv_.notify_one();
}

void Workers::stop(std::chrono::milliseconds grace) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (stopping_ && threads_.empty()) return;
    stopping_ = true;
    cv_.notify_all();
  }
  // Jobs in hand finish within the grace, or are given back (the pipeline cannot be interrupted
  // mid-run; its runs are bounded by the sandbox's wall clock, so the threads end soon after).
  {
    std::unique_lock<std::mutex> lock(mu_);
    if (!cv_.wait_for(lock, grace, [this] {
          for (const auto& j : in_hand_)
            if (j) return false;
          return true;
        }))
      for (const auto& j : in_hand_)
        if (j) {
          try {
            store_.release(*j);  // its grade, if it still comes, is refused: the lease is gone
          } catch (const std::exception& e) {
            std::fprintf(stderr, "glgrade: cannot give job %lld back: %s\n",
                         static_cast<long long>(j->id), e.what());
          }
        }
  }
  for (auto& t : threads_) t.join();
  threads_.clear();
  metrics_.workers = 0;
}

void Workers::loop(int index) {
  sandbox::Policy policy;
  policy.slot = config_.slot_base + index * run::RunnerPool::kSlots;
  if (config_.no_sandbox) policy.isolation = sandbox::Isolation::unsafe_none;
  run::StepLimits limits;
  std::unique_ptr<run::RunnerPool> pool;
  try {
    // Without a folder (shader_db_ ""), the pool's runners have no cache, as the runs then ask.
    pool = std::make_unique<run::RunnerPool>(
        run::Install::from_build(), policy, limits.run, 1,
        sandbox::ShaderCache{sandbox::ShaderCache::Mode::read, shader_db_}, run::Serving::served);
    pool->refill();  // from this thread, which the runners' boxes die with
    metrics_.pool_warm += static_cast<int>(pool->waiting());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glgrade worker %d: no warm runner (%s); runs start their own\n", index,
                 e.what());
    pool.reset();
  }
  const std::string name = id_ + "/" + std::to_string(index);
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (stopping_) break;
    }
    std::optional<Job> job;
    try {
      job = store_.claim(name, config_.lease_seconds * 1000LL, config_.max_attempts);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "glgrade worker %d: cannot claim a job: %s\n", index, e.what());
    }
    if (!job) {
      std::unique_lock<std::mutex> lock(mu_);
      const long seen = wakes_;
      // Other processes add jobs too (several API servers): look again at least twice a second.
      cv_.wait_for(lock, std::chrono::milliseconds(500),
                   [&] { return stopping_ || wakes_ != seen; });
      continue;
    }
    ++metrics_.workers_busy;
    {
      std::lock_guard<std::mutex> lock(mu_);
      in_hand_[index] = job;
    }
    const int warm_before = pool ? static_cast<int>(pool->waiting()) : 0;
    grade_job(index, *job, pool.get());
    if (pool) {
      pool->refill();
      metrics_.pool_warm += static_cast<int>(pool->waiting()) - warm_before;
    }
    --metrics_.workers_busy;
    std::lock_guard<std::mutex> lock(mu_);
    in_hand_[index].reset();
    cv_.notify_all();  // stop() waits for jobs in hand
  }
  if (pool) metrics_.pool_warm -= static_cast<int>(pool->waiting());
}

void Workers::grade_job(int index, const Job& job, void* pool_ptr) {
  auto* pool = static_cast<run::RunnerPool*>(pool_ptr);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string work =
      config_.data_dir + "/work/job-" + std::to_string(job.id) + "-" + std::to_string(job.attempt);
  // The lease is renewed while the pipeline runs; losing it (another worker took the job after
  // this one was too slow) makes the grade worthless: complete() refuses it.
  std::mutex lease_mu;
  std::condition_variable lease_cv;
  bool graded = false;
  std::thread renewer([&] {
    std::unique_lock<std::mutex> lock(lease_mu);
    const auto every = std::chrono::milliseconds(config_.lease_seconds * 1000 / 3);
    while (!lease_cv.wait_for(lock, every, [&] { return graded; })) {
      try {
        if (!store_.renew(job, config_.lease_seconds * 1000LL)) return;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "glgrade worker %d: cannot renew the lease of job %lld: %s\n", index,
                     static_cast<long long>(job.id), e.what());
      }
    }
  });
  auto finish_renewing = [&] {
    {
      std::lock_guard<std::mutex> lock(lease_mu);
      graded = true;
    }
    lease_cv.notify_all();
    if (renewer.joinable()) renewer.join();
  };
  try {
    const std::optional<Submission> sub = store_.submission(job.submission_id);
    if (!sub) throw grade::GraderFault("the job's submission is gone");
    const std::optional<Assignment> a = store_.assignment(sub->course, sub->assignment);
    if (!a) throw run::InputError("the assignment " + sub->assignment + " no longer exists");
    const RubricPtr rubric = catalog_.rubric(*a);
    if (auto same =
            store_.same_grade(sub->files_sha, sub->course, sub->assignment, rubric->version)) {
      finish_renewing();
      if (store_.complete(job, *same))
        ++metrics_.reused;
      else
        ++metrics_.lost_leases;
      metrics_.observe_grading(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      return;
    }
    std::error_code ec;
    fs::remove_all(work, ec);
    fs::create_directories(work + "/files");
    // Under the student's own names: the runner stages them under safe ones and names them
    // back to the student in every message.
    std::vector<sandbox::UploadedFile> files;
    std::vector<std::string> paths;
    for (NamedBytes& f : store_.submission_files(job.submission_id)) {
      paths.push_back(work + "/files/" + f.name);
      files.push_back({f.name, std::move(f.bytes)});
    }
    const int dfd = ::open((work + "/files").c_str(), O_DIRECTORY | O_RDONLY | O_CLOEXEC);
    const std::string err =
        dfd < 0 ? "cannot open the work folder" : sandbox::write_student_files(dfd, files);
    if (dfd >= 0) ::close(dfd);
    if (!err.empty()) throw grade::GraderFault("cannot write the submission's files: " + err);

    grade::Environment env;
    env.policy.slot = config_.slot_base + index * run::RunnerPool::kSlots;
    if (config_.no_sandbox) env.policy.isolation = sandbox::Isolation::unsafe_none;
    env.pool = pool;
    env.cache_dir = config_.cache();
    env.shader_db = shader_db_;
    env.references_write_shaders = catalog_.is_builtin(*rubric);
    const std::string out = work + "/out";
    const grade::Graded g = grade::grade_submission(*rubric, paths, out, grade::Lang::ro, env,
                                                    [&](const std::string& stage) {
                                                      if (stage != "graded")
                                                        store_.set_stage(job, stage);
                                                    });
    GradeRecord rec;
    rec.score = g.result.score;
    rec.max_score = g.result.max_score;
    rec.verdict = g.result.verdict;
    rec.rubric_version = rubric->version;
    rec.grade_json = g.grade_json.dump(-1, ' ', false, json::error_handler_t::replace);
    rec.outputs = outputs_of(out);
    // The reference's frames, for the pages' flip between reference and submission.
    const grade::Runs& ref = g.reference;  // not loaded again: its frames were decoded once
    for (size_t i = 0; i < ref.scenarios.size() && i < rubric->scenarios.size(); ++i)
      for (const auto& [capture, file] : ref.scenarios[i].frame_files)
        rec.outputs.push_back({"reference/" + rubric->scenarios[i].id + "/" + capture + ".png",
                               glgrade::read_file(file, kMaxKeptFileBytes)});
    finish_renewing();
    if (g.result.verdict == "internal_error") {
      // The grader's fault, never the student's: tried again, up to max_attempts.
      store_.fail(job, "internal error: " + g.result.verdict_text.en, /*retry=*/true);
    } else if (store_.complete(job, rec)) {
      ++metrics_.graded;
    } else {
      ++metrics_.lost_leases;
      std::fprintf(stderr, "glgrade worker %d: job %lld was taken over; its grade is discarded\n",
                   index, static_cast<long long>(job.id));
    }
  } catch (const run::InputError& e) {
    finish_renewing();
    store_.fail(job, e.what(), /*retry=*/false);
  } catch (const std::exception& e) {
    finish_renewing();
    std::fprintf(stderr, "glgrade worker %d: job %lld: %s\n", index, static_cast<long long>(job.id),
                 e.what());
    try {
      store_.fail(job, std::string("internal error: ") + e.what(), /*retry=*/true);
    } catch (const std::exception&) {
    }
  }
  metrics_.observe_grading(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  std::error_code ec;
  fs::remove_all(work, ec);
}

}  // namespace glgrade::server
