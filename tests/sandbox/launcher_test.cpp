// The launcher's mechanics, through the unsafe_none isolation (a plain child with rlimits) and
// the box: descriptors, environment, stdin, caps, the wall clock, accounting.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

#include "sandbox/chain.h"
#include "sandbox/mounts.h"
#include "sandbox/sandbox.h"
#include "tests/common/host_accounting.h"

namespace glgrade::sandbox {
namespace {

Spec shell(const std::string& script) {
  Spec s;
  s.argv = {"/bin/sh", "-c", script};
  s.env = {"PATH=/usr/bin:/bin", "ONLY=this"};
  s.limits.wall_seconds = 5;
  return s;
}
const Policy kUnsafe{Isolation::unsafe_none, 0};
const Policy kBox{Isolation::sandboxed, 170};

TEST(Launcher, CollectsEachChannelSeparately) {
  Spec s = shell("echo out; echo err >&2; echo res >&3");
  s.outputs = {{1, 100}, {2, 100}, {3, 100}};
  for (const Policy& p : {kUnsafe, kBox}) {
    Result r = run(s, p);
    ASSERT_EQ(r.verdict, Verdict::ok) << r.detail;
    EXPECT_EQ(r.outputs[0].data, "out\n");
    EXPECT_EQ(r.outputs[1].data, "err\n");
    EXPECT_EQ(r.outputs[2].data, "res\n");
  }
}

TEST(Launcher, EnvironmentIsExactlyTheSpecsWhenUnsafe) {
  ::setenv("GLGRADE_LEAK", "1", 1);
  Result r = run(shell("env"), kUnsafe);
  ::unsetenv("GLGRADE_LEAK");
  EXPECT_EQ(r.outputs[0].data.find("GLGRADE_LEAK"), std::string::npos);
  EXPECT_NE(r.outputs[0].data.find("ONLY=this"), std::string::npos);
}

TEST(Launcher, BoxEnvironmentForcesTheShaderCacheOffAndFillsDefaults) {
  auto env = box_environment({"MESA_SHADER_CACHE_DISABLE=false", "MESA_SHADER_CACHE_DIR=/box",
                              "MESA_DISK_CACHE_SINGLE_FILE=1",
                              "MESA_DISK_CACHE_READ_ONLY_FOZ_DBS=../../x", "HOME=/work", "X=1"});
  auto has = [&](const std::string& e) { return std::count(env.begin(), env.end(), e) == 1; };
  EXPECT_TRUE(has("MESA_SHADER_CACHE_DISABLE=true"));
  EXPECT_FALSE(has("MESA_SHADER_CACHE_DISABLE=false"));
  // A step cannot point Mesa at a cache of its own choosing.
  for (const std::string& e : env) {
    EXPECT_NE(e.rfind("MESA_SHADER_CACHE_DIR=", 0), 0u) << e;
    EXPECT_NE(e.rfind("MESA_DISK_CACHE_", 0), 0u) << e;
  }
  EXPECT_TRUE(has("HOME=/work"));
  EXPECT_TRUE(has("X=1"));
  EXPECT_TRUE(has("LP_NUM_THREADS=2"));
  EXPECT_TRUE(has("MALLOC_ARENA_MAX=2"));
}

TEST(Launcher, ALoweredCpuLimitStopsAStepAlreadyStarted) {
  Spec s = shell("read go; while :; do :; done");  // spins once it is given its line
  s.stdin_pipe = true;
  s.limits.cpu_seconds = 5;
  auto proc = start(s, kBox);
  proc->lower_cpu_limit(1);
  proc->lower_cpu_limit(3);  // never raised again
  (void)!::write(proc->stdin_fd(), "go\n", 3);
  proc->close_stdin();
  const Result r = proc->wait();
  EXPECT_EQ(r.verdict, Verdict::time_limit) << r.detail;
  EXPECT_NE(r.detail.find("(limit 1.0 s)"), std::string::npos) << r.detail;
  EXPECT_LT(r.cpu_seconds, 2.0) << r.detail;
}

TEST(Launcher, StdinPipeDeliversALineSentAfterLaunch) {
  Spec s = shell("read cmd path; echo \"got $cmd $path\"");
  s.stdin_pipe = true;
  for (const Policy& p : {kUnsafe, kBox}) {
    auto proc = start(s, p);
    ASSERT_GE(proc->stdin_fd(), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const char line[] = "go /work/student.so\n";
    ASSERT_EQ(::write(proc->stdin_fd(), line, sizeof line - 1),
              static_cast<ssize_t>(sizeof line - 1));
    Result r = proc->wait();
    EXPECT_EQ(r.outputs[0].data, "got go /work/student.so\n");
  }
}

// The service grades in several threads at once: a descriptor closed twice (once to send EOF,
// once when the Process ends) was another run's pipe by then, whose runner then saw EOF.
TEST(Launcher, ClosingStdinLeavesADescriptorOpenedAfterwardsAlone) {
  Spec s = shell("cat >/dev/null; echo done");
  s.stdin_pipe = true;
  auto proc = start(s, kUnsafe);
  const int was = proc->stdin_fd();
  proc->close_stdin();
  EXPECT_EQ(proc->stdin_fd(), -1);
  const int other = ::open("/dev/null", O_RDONLY | O_CLOEXEC);  // takes the freed number
  ASSERT_EQ(other, was);
  EXPECT_EQ(proc->wait().outputs[0].data, "done\n");
  proc.reset();
  EXPECT_NE(::fcntl(other, F_GETFD), -1) << "the Process closed a descriptor it no longer owned";
  ::close(other);
}

TEST(Launcher, NoStdinPipeMeansEmptyStdin) {
  auto proc = start(shell("cat; echo done"), kUnsafe);
  EXPECT_EQ(proc->stdin_fd(), -1);
  EXPECT_EQ(proc->wait().outputs[0].data, "done\n");
}

TEST(Launcher, CapTruncatesAndReportsAtTheBoundary) {
  Spec s = shell("printf 1234567890");
  s.outputs = {{1, 10}};
  Result at = run(s, kUnsafe);
  EXPECT_EQ(at.verdict, Verdict::ok);
  EXPECT_FALSE(at.outputs[0].truncated);
  s.outputs = {{1, 9}};
  Result over = run(s, kUnsafe);
  EXPECT_EQ(over.verdict, Verdict::output_limit);
  EXPECT_TRUE(over.outputs[0].truncated);
  EXPECT_EQ(over.outputs[0].data, "123456789");
}

TEST(Launcher, WallClockKillsTheWholeProcessGroup) {
  Spec s = shell("(sleep 30; echo late) & sleep 30");
  s.limits.wall_seconds = 0.5;
  auto t0 = std::chrono::steady_clock::now();
  Result r = run(s, kUnsafe);
  double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.verdict, Verdict::time_limit);
  EXPECT_NE(r.detail.find("wall"), std::string::npos);
  EXPECT_LT(took, 2.0);
  EXPECT_EQ(r.outputs[0].data, "");
}

TEST(Launcher, ExitCodesAndSignalsAreReported) {
  EXPECT_EQ(run(shell("exit 7"), kUnsafe).exit_code, 7);
  Result r = run(shell("kill -SEGV $$"), kUnsafe);
  EXPECT_EQ(r.verdict, Verdict::runtime_error);
  EXPECT_EQ(r.signal, 11);
  Result b = run(shell("kill -SEGV $$"), kBox);
  EXPECT_EQ(b.signal, 11);
}

TEST(Launcher, AccountingIsFilled) {
  Result r = run(shell("i=0; while [ $i -lt 20000 ]; do i=$((i+1)); done"), kBox);
  ASSERT_EQ(r.verdict, Verdict::ok) << r.detail;
  EXPECT_GT(r.cpu_seconds, 0.005);
  EXPECT_GE(r.wall_seconds, r.cpu_seconds * 0.5);
  EXPECT_GT(r.peak_memory_bytes, 100u << 10);
  // What this host has: cgroup1 on a v1 or hybrid host, cgroup2 on a unified one (most
  // containers), where the same assertion runs the v2 path.
  EXPECT_EQ(r.memory_accounting, glgrade::host::host_memory_accounting());
  EXPECT_NE(r.memory_accounting, "") << "every launch says how its memory was accounted";
  EXPECT_EQ(r.isolation, "bubblewrap+seccomp");
  EXPECT_GE(r.peak_tasks, 1);
  EXPECT_EQ(run(shell("true"), kUnsafe).isolation, "none (UNSAFE)");
}

// A box is a session of its own (bwrap --new-session), hence an autogroup of its own, weighed by
// the scheduler like the whole service: a step's cgroup carries its weight instead.
TEST(Launcher, AStepRunsAtTheCpuWeightOfItsLimits) {
  const std::string accounting = host::host_memory_accounting();
  if (accounting == "rlimit") GTEST_SKIP() << "no writable cgroups on this host";
  const std::string parent = host::host_group_dir("cpu");
  if (parent.empty()) GTEST_SKIP() << "no cpu hierarchy";
  std::string file, want;
  if (accounting == "cgroup2") {
    if (host::host_file(parent + "/cgroup.subtree_control").find("cpu") == std::string::npos)
      GTEST_SKIP() << "the cpu controller is not delegated here";
    file = "cpu.weight", want = "10";
  } else {
    file = "cpu.shares", want = "102";  // 10 * 1024 / 100
  }
  Spec s = shell("sleep 2");
  s.limits.cpu_weight = 10;
  auto proc = start(s, kBox);
  const std::string prefix = "glgrade-" + std::to_string(::getpid()) + "-";
  std::string seen;
  for (const auto& e : std::filesystem::directory_iterator(parent))
    if (e.path().filename().string().rfind(prefix, 0) == 0)
      seen = host::host_file(e.path().string() + "/" + file);
  Result r = proc->wait();
  EXPECT_EQ(r.verdict, Verdict::ok) << r.detail;
  while (!seen.empty() && std::isspace(static_cast<unsigned char>(seen.back()))) seen.pop_back();
  EXPECT_EQ(seen, want) << parent << "/" << prefix << "*/" << file;
}

// A host that dies while a box starts can leave the box's pid 1 behind (bwrap's
// --die-with-parent misses when the outer bwrap is killed first): it sleeps in the dead host's
// group. The next launch of any host kills what such a group holds and removes it; a group of a
// host in another pid namespace (whose pid means nothing here) is left alone.
TEST(Launcher, WhatADeadHostLeftInItsGroupIsKilledByTheNextLaunch) {
  const std::string accounting = host::host_memory_accounting();
  if (accounting == "rlimit") GTEST_SKIP() << "no writable cgroups on this host";
  const std::string parent = host::host_group_dir("pids");
  char link[64] = {};
  ASSERT_GT(::readlink("/proc/self/ns/pid", link, sizeof link - 1), 0);
  std::string ns = link;  // "pid:[4026531836]"
  ns = ns.substr(ns.find('[') + 1, ns.find(']') - ns.find('[') - 1);
  const pid_t dead = ::fork();
  if (dead == 0) _exit(0);
  ASSERT_GT(dead, 0);
  ::waitpid(dead, nullptr, 0);
  // One group of the dead host of our namespace, one of a host of another namespace.
  const std::string ours = parent + "/glgrade-" + std::to_string(dead) + "-0-" + ns;
  const std::string theirs = parent + "/glgrade-" + std::to_string(dead) + "-1-1";
  std::vector<std::pair<std::string, pid_t>> left;
  for (const std::string& group : {ours, theirs}) {
    ASSERT_EQ(::mkdir(group.c_str(), 0700), 0) << group << ": " << std::strerror(errno);
    const pid_t p = ::fork();
    if (p == 0) {
      ::pause();
      _exit(0);
    }
    ASSERT_GT(p, 0);
    left.emplace_back(group, p);
    std::ofstream procs(group + "/cgroup.procs");
    procs << p << std::flush;
    ASSERT_TRUE(procs.good()) << "cannot move a process into " << group;
  }
  EXPECT_EQ(run(shell("true"), kBox).verdict, Verdict::ok);
  int status = 0;
  pid_t reaped = 0;
  for (int i = 0; i < 200 && reaped == 0; ++i) {
    reaped = ::waitpid(left[0].second, &status, WNOHANG);
    if (reaped == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const bool theirs_alive = ::waitpid(left[1].second, nullptr, WNOHANG) == 0;
  for (const auto& [group, p] : left) {  // leave nothing behind, whatever the outcome
    ::kill(p, SIGKILL);
    ::waitpid(p, nullptr, 0);
    for (int i = 0; i < 100 && ::rmdir(group.c_str()) != 0 && errno == EBUSY; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(reaped, left[0].second) << "the left-behind process still runs";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  EXPECT_TRUE(theirs_alive) << "a group of another pid namespace's host was emptied";
}

// A step is started without copying the host's memory (as fork() would): after a fork every page
// of a busy service became copy-on-write, and each thread's next write to any of them faulted.
TEST(Launcher, StartingAStepLeavesTheHostsMemoryAsItWas) {
  constexpr size_t kBytes = 64 << 20;  // 16384 pages
  std::vector<char> touched(kBytes, 1);
  auto minor_faults = [] {
    rusage ru{};
    ::getrusage(RUSAGE_SELF, &ru);
    return ru.ru_minflt;
  };
  // The sandbox's probe, once per process, is a fork of its own: its copy-on-write marks are
  // cleared by writing each page once before the measure.
  ASSERT_EQ(check_available(), "");
  for (size_t i = 0; i < kBytes; i += 4096) touched[i] = 3;
  for (const Policy& p : {kUnsafe, kBox}) {
    std::unique_ptr<Process> step = start(shell("sleep 0.3"), p);
    const long before = minor_faults();
    for (size_t i = 0; i < kBytes; i += 4096) touched[i] = 2;  // written while the step lives
    const long faults = minor_faults() - before;
    EXPECT_EQ(step->wait().verdict, Verdict::ok);
    EXPECT_LT(faults, 1000) << (p.isolation == Isolation::sandboxed ? "box: " : "unsafe: ")
                            << "writing 16384 pages of the host took " << faults
                            << " page faults while a step ran";
  }
}

TEST(Launcher, BadSpecsAreInternalErrorsNotTheProgramsFault) {
  Spec s = shell("true");
  s.binds = {{"/nonexistent-host-dir", "/work", false}};
  EXPECT_EQ(run(s, kBox).verdict, Verdict::internal_error);
  s.binds = {{"/tmp", "/work/../etc", false}};
  EXPECT_EQ(run(s, kBox).verdict, Verdict::internal_error);
  Spec rel = shell("true");
  rel.argv[0] = "sh";
  EXPECT_EQ(run(rel, kUnsafe).verdict, Verdict::internal_error);
  Spec slot = shell("true");
  EXPECT_EQ(run(slot, Policy{Isolation::sandboxed, kMaxSlots}).verdict, Verdict::internal_error);
}

TEST(Launcher, SandboxIsAvailableHere) {
  EXPECT_EQ(check_available(), "");
}

TEST(Mounts, BoxPathsMustBeNormalisedAndAbsolute) {
  EXPECT_TRUE(valid_box_path("/"));
  EXPECT_TRUE(valid_box_path("/work"));
  EXPECT_TRUE(valid_box_path("/work/a.b"));
  EXPECT_FALSE(valid_box_path("work"));
  EXPECT_FALSE(valid_box_path("/work/"));
  EXPECT_FALSE(valid_box_path("/work/../etc"));
  EXPECT_FALSE(valid_box_path("/work//x"));
  EXPECT_FALSE(valid_box_path("/./x"));
  EXPECT_FALSE(valid_box_path(""));
}

}  // namespace
}  // namespace glgrade::sandbox
