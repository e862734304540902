#include "sandbox/served.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <nlohmann/json.hpp>

#include "sandbox/launch.h"
#include "sandbox/verdict.h"

namespace glgrade::sandbox {
namespace {

using Clock = std::chrono::steady_clock;

class ServedBoxImpl final : public ServedBox {
 public:
  ServedBoxImpl(const Spec& spec, const Policy& policy) : spec_(spec) {
    spec_.stdin_pipe = true;
    spec_.outputs.push_back({kServedStatusFd, 4096});
    // Unsandboxed, the server's sweep of "every other process" would be the host user's.
    if (policy.isolation == Isolation::unsafe_none) return;
    prep_ = prepare_sandboxed(spec_, policy);
    if (prep_.setup_error.empty()) st_ = spawn_step(spec_, prep_);
    for (auto& [fd, target] : prep_.extra_fds) ::close(fd);
    prep_.extra_fds.clear();
    usable_ = prep_.setup_error.empty() && st_.pid > 0 && !st_.reaped;
  }

  ~ServedBoxImpl() override {
    end_box();
    for (int fd : st_.out_fds)
      if (fd >= 0) ::close(fd);
    if (st_.stdin_fd >= 0) ::close(st_.stdin_fd);
    if (st_.pidfd >= 0) ::close(st_.pidfd);
  }

  bool usable() const override { return usable_; }
  int served() const override { return served_; }

  std::optional<Result> serve(const std::string& request, const Limits& limits) override {
    if (!usable_) return std::nullopt;
    usable_ = false;  // until the server has answered and said the box is clean
    Cgroup* cg = prep_.cgroup.get();
    const double cpu0 = cg ? cg->cpu_seconds() : 0;
    const long oom0 = cg ? cg->oom_kills() : 0;
    const bool peak_reset = cg && cg->reset_peak_memory();

    Observation o;
    o.limits = spec_.limits;
    o.limits.cpu_seconds = limits.cpu_seconds;
    o.limits.wall_seconds = limits.wall_seconds;
    o.memory_rlimit_only = prep_.memory_accounting == "rlimit";
    const size_t steps_channels = spec_.outputs.size() - 1;
    outputs_.assign(steps_channels, Output{});
    status_.clear();

    const auto t0 = Clock::now();
    if (!write_to_step(st_.stdin_fd, request + "\n")) {
      end_box();
      return std::nullopt;
    }
    const auto deadline =
        t0 + std::chrono::duration_cast<Clock::duration>(
                 std::chrono::duration<double>(limits.wall_seconds));
    bool answered = false, box_ended = false;
    while (!answered && !box_ended && o.host_kill == HostKill::none) {
      const auto now = Clock::now();
      if (now >= deadline) {
        o.host_kill = HostKill::wall_time;
        break;
      }
      std::vector<pollfd> pfds;
      for (int fd : st_.out_fds) pfds.push_back({fd, POLLIN, 0});
      pfds.push_back({st_.pidfd, POLLIN, 0});
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count();
      int n = ::poll(pfds.data(), pfds.size(), static_cast<int>(std::clamp<long long>(left, 1, 100)));
      if (n < 0 && errno != EINTR) break;
      for (size_t i = 0; i < st_.out_fds.size(); ++i)
        if (pfds[i].revents) drain(i, o);
      answered = status_.find('\n') != std::string::npos;
      if (pfds.back().revents) box_ended = true;
      if (!answered && cg && o.host_kill == HostKill::none &&
          cg->cpu_seconds() - cpu0 > limits.cpu_seconds)
        o.host_kill = HostKill::cpu_time;
    }
    o.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    nlohmann::json report;
    if (answered) {
      // The server reports once every process of the step is gone: what they wrote is all in
      // the pipes now.
      for (size_t i = 0; i < st_.out_fds.size(); ++i) drain(i, o);
      const std::string line = status_.substr(0, status_.find('\n'));
      if (line.rfind("done ", 0) == 0) report = nlohmann::json::parse(line.substr(5), nullptr, false);
      if (!report.is_object()) answered = false;  // not a served box's answer
    }
    const double cg_cpu = cg ? std::max(0.0, cg->cpu_seconds() - cpu0) : 0;
    o.oom_kills = cg ? cg->oom_kills() - oom0 : 0;
    Result r;
    if (answered && o.host_kill == HostKill::none) {
      o.exited = report.value("exited", false);
      o.exit_code = report.value("code", -1);
      o.signal = report.value("signal", 0);
      o.cpu_seconds = std::max(report.value("cpu_seconds", 0.0), cg_cpu);
      o.peak_memory_bytes = peak_reset ? cg->peak_memory()
                                       : static_cast<uint64_t>(report.value("maxrss_kb", 0)) * 1024;
      usable_ = report.value("clean", false);
      if (!usable_) end_box();
    } else {
      // Killed by the host, or the box ended under the step (its memory limit, or the step
      // killing its server). Only the first two are verdicts; the last is asked again elsewhere.
      end_box();
      if (o.host_kill == HostKill::none && o.oom_kills <= 0) return std::nullopt;
      o.exited = false;
      o.signal = SIGKILL;
      o.cpu_seconds = cg_cpu;
      o.peak_memory_bytes = cg ? cg->peak_memory() : 0;
    }
    ++served_;
    fill_result(o, r);
    r.memory_accounting = prep_.memory_accounting;
    r.isolation = "bubblewrap+seccomp";
    r.peak_tasks = cg ? cg->peak_tasks() : 0;
    r.outputs = std::move(outputs_);
    return r;
  }

 private:
  // Reads what channel i has now; the status channel goes to status_, the others to the step's
  // outputs under their caps (an overflow kills the box, as it would the step's own box).
  void drain(size_t i, Observation& o) {
    char buf[65536];
    const bool status = i + 1 == st_.out_fds.size();
    for (;;) {
      ssize_t n = ::read(st_.out_fds[i], buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return;
      if (status) {
        if (status_.size() < 4096) status_.append(buf, static_cast<size_t>(n));
        continue;
      }
      if (append_capped(outputs_[i], buf, static_cast<size_t>(n), spec_.outputs[i].cap_bytes)) {
        if (o.truncated_channel < 0) o.truncated_channel = spec_.outputs[i].child_fd;
        if (o.host_kill == HostKill::none) o.host_kill = HostKill::output_cap;
      }
    }
  }

  // Kills the box, whatever it is doing, and reaps it.
  void end_box() {
    usable_ = false;
    if (st_.pid <= 0 || st_.reaped) return;
    kill_step(st_, prep_.cgroup.get());
    int status;
    ::waitpid(st_.pid, &status, 0);
    st_.reaped = true;
  }

  Spec spec_;
  Prepared prep_;
  Started st_;
  bool usable_ = false;
  int served_ = 0;
  std::vector<Output> outputs_;
  std::string status_;
};

}  // namespace

std::unique_ptr<ServedBox> start_served(const Spec& spec, const Policy& policy) {
  return std::make_unique<ServedBoxImpl>(spec, policy);
}

}  // namespace glgrade::sandbox
