#include "pool.h"

#include <filesystem>

#include "staging.h"
#include "steps.h"

namespace glgrade::run {

WarmRunner::~WarmRunner() {
  proc.reset();  // a runner that still waits is killed with its box
  served.reset();
  if (!work.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(work, ec);
  }
}

RunnerPool::RunnerPool(Install install, sandbox::Policy policy, sandbox::Limits limits, size_t size,
                       sandbox::ShaderCache shaders, Serving serving)
    : install_(std::move(install)),
      policy_(policy),
      limits_(limits),
      // Never writing; and a cache without a folder is none, as a run without one asks.
      shaders_(shaders.mode == sandbox::ShaderCache::Mode::write || shaders.host_dir.empty()
                   ? sandbox::ShaderCache{}
                   : std::move(shaders)),
      size_(size),
      serving_(policy.isolation == sandbox::Isolation::sandboxed ? serving
                                                                 : Serving::one_program) {}

RunnerPool::~RunnerPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
  }
  wake_.notify_all();
  if (filler_.joinable()) filler_.join();
  ready_.clear();  // kills the waiting runners, removes their folders
  ready_vrml_.clear();
}

void RunnerPool::refill_async() {
  std::lock_guard<std::mutex> lock(mu_);
  refill_wanted_ = true;
  if (!filler_.joinable())
    filler_ = std::thread([this] {
      std::unique_lock<std::mutex> lock(mu_);
      for (;;) {
        wake_.wait(lock, [this] { return refill_wanted_ || closing_; });
        if (closing_) return;
        refill_wanted_ = false;
        lock.unlock();
        refill();
        lock.lock();
      }
    });
  wake_.notify_all();
}

std::unique_ptr<WarmRunner> RunnerPool::start_one(bool vrml) {
  auto w = std::make_unique<WarmRunner>();
  w->vrml = vrml;
  w->work = make_work_dir();
  w->policy = policy_;
  {
    std::lock_guard<std::mutex> lock(mu_);
    w->policy.slot = policy_.slot + next_slot_;
    next_slot_ = (next_slot_ + 1) % kSlots;
  }
  const View v = view_for(w->policy, w->work, install_);
  sandbox::Spec spec = runner_spec(v, w->work, install_, w->policy, limits_, shaders_);
  if (vrml || serving_ == Serving::served) {
    spec.argv = vrml ? std::vector<std::string>{v.vrml, "--serve"}
                     : std::vector<std::string>{v.runtime + "/glgrade-runner", "--serve",
                                                "--include", v.include};
    w->served = sandbox::start_served(spec, w->policy);
    return w;
  }
  spec.argv = {v.runtime + "/glgrade-runner", "--warm", "--include", v.include};
  spec.stdin_pipe = true;
  w->proc = sandbox::start(spec, w->policy);
  return w;
}

void RunnerPool::give_back(std::unique_ptr<WarmRunner> w) {
  if (!w || !w->served || !w->served->usable() || w->served->served() >= kMaxServed) return;
  std::lock_guard<std::mutex> lock(mu_);
  auto& q = w->vrml ? ready_vrml_ : ready_;
  if (closing_ || q.size() >= size_) return;
  q.push_back(std::move(w));
}

std::unique_ptr<WarmRunner> RunnerPool::first_usable(std::deque<std::unique_ptr<WarmRunner>>& q) {
  while (!q.empty()) {
    std::unique_ptr<WarmRunner> w = std::move(q.front());
    q.pop_front();
    if (!w->served || w->served->usable()) return w;
  }
  return nullptr;
}

std::unique_ptr<WarmRunner> RunnerPool::take() {
  std::lock_guard<std::mutex> lock(mu_);
  return first_usable(ready_);
}

std::unique_ptr<WarmRunner> RunnerPool::take_vrml() {
  std::lock_guard<std::mutex> lock(mu_);
  if (serving_ != Serving::served || install_.vrml_renderer.empty()) return nullptr;
  vrml_wanted_ = true;  // from the first scene on, the refills keep one
  return first_usable(ready_vrml_);
}

void RunnerPool::refill() {
  for (;;) {
    bool vrml = false;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (ready_.size() >= size_) {
        if (!vrml_wanted_ || ready_vrml_.size() >= size_) return;
        vrml = true;
      }
    }
    std::unique_ptr<WarmRunner> w = start_one(vrml);
    std::lock_guard<std::mutex> lock(mu_);
    (vrml ? ready_vrml_ : ready_).push_back(std::move(w));
  }
}

size_t RunnerPool::waiting() {
  std::lock_guard<std::mutex> lock(mu_);
  return ready_.size();
}

}  // namespace glgrade::run
