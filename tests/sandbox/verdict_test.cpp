// The verdict rules, both sides of each threshold, without launching anything.
#include <gtest/gtest.h>
#include <signal.h>

#include "sandbox/verdict.h"

namespace glgrade::sandbox {
namespace {

Observation exited(int code) {
  Observation o;
  o.exited = true;
  o.exit_code = code;
  return o;
}
Observation killed(int sig) {
  Observation o;
  o.signal = sig;
  return o;
}

TEST(Verdict, ExitZeroIsOkAndNonZeroIsRuntimeError) {
  EXPECT_EQ(classify(exited(0)).verdict, Verdict::ok);
  Classified c = classify(exited(3));
  EXPECT_EQ(c.verdict, Verdict::runtime_error);
  EXPECT_EQ(c.exit_code, 3);
}

TEST(Verdict, SignalNamesAreReported) {
  Classified c = classify(killed(SIGSEGV));
  EXPECT_EQ(c.verdict, Verdict::runtime_error);
  EXPECT_EQ(c.signal, SIGSEGV);
  EXPECT_EQ(c.detail, "killed by SIGSEGV");
}

TEST(Verdict, BwrapExitCodesAbove128AreSignalsOnlyWhenSandboxed) {
  Observation o = exited(128 + SIGSYS);
  EXPECT_EQ(classify(o).verdict, Verdict::runtime_error);  // unsandboxed: a plain exit code
  o.exit_code_encodes_signal = true;
  EXPECT_EQ(classify(o).verdict, Verdict::security_violation);
  o.exit_code = 128;  // not a signal
  EXPECT_EQ(classify(o).exit_code, 128);
  o.exit_code = 255;  // exit(-1): not a signal either
  EXPECT_EQ(classify(o).exit_code, 255);
}

TEST(Verdict, SetupErrorIsInternalErrorWhateverElseHappened) {
  Observation o = exited(0);
  o.setup_error = "bwrap missing";
  EXPECT_EQ(classify(o).verdict, Verdict::internal_error);
  EXPECT_EQ(classify(o).detail, "bwrap missing");
}

TEST(Verdict, HostKillsWinOverTheResultingSignal) {
  Observation o = killed(SIGKILL);
  o.host_kill = HostKill::wall_time;
  EXPECT_EQ(classify(o).verdict, Verdict::time_limit);
  EXPECT_NE(classify(o).detail.find("wall"), std::string::npos);
  o.host_kill = HostKill::cpu_time;
  EXPECT_NE(classify(o).detail.find("CPU"), std::string::npos);
  o.host_kill = HostKill::output_cap;
  o.truncated_channel = 1;
  EXPECT_EQ(classify(o).verdict, Verdict::output_limit);
}

TEST(Verdict, OomKillIsMemoryLimit) {
  Observation o = killed(SIGKILL);
  EXPECT_EQ(classify(o).verdict, Verdict::runtime_error);
  o.oom_kills = 1;
  EXPECT_EQ(classify(o).verdict, Verdict::memory_limit);
}

TEST(Verdict, CpuLimitSignals) {
  EXPECT_EQ(classify(killed(SIGXCPU)).verdict, Verdict::time_limit);
  Observation o = killed(SIGKILL);
  o.limits.cpu_seconds = 2;
  o.cpu_seconds = 1.9;
  EXPECT_EQ(classify(o).verdict, Verdict::runtime_error);
  o.cpu_seconds = 2.0;
  EXPECT_EQ(classify(o).verdict, Verdict::time_limit);
}

TEST(Verdict, FileSizeSignalIsOutputLimit) {
  EXPECT_EQ(classify(killed(SIGXFSZ)).verdict, Verdict::output_limit);
}

TEST(Verdict, TruncatedOutputOfASuccessfulRunIsOutputLimit) {
  Observation o = exited(0);
  o.truncated_channel = 2;
  EXPECT_EQ(classify(o).verdict, Verdict::output_limit);
}

TEST(Verdict, CrashNearTheAddressSpaceLimitIsMemoryLimitOnlyWithoutCgroup) {
  Observation o = killed(SIGABRT);
  o.limits.memory_bytes = 100 << 20;
  o.peak_memory_bytes = 95 << 20;
  EXPECT_EQ(classify(o).verdict, Verdict::runtime_error);
  o.memory_rlimit_only = true;
  EXPECT_EQ(classify(o).verdict, Verdict::memory_limit);
  o.peak_memory_bytes = 80 << 20;
  EXPECT_EQ(classify(o).verdict, Verdict::runtime_error);
}

TEST(Verdict, EveryVerdictHasItsRunJsonName) {
  EXPECT_STREQ(to_string(Verdict::ok), "ok");
  EXPECT_STREQ(to_string(Verdict::runtime_error), "runtime_error");
  EXPECT_STREQ(to_string(Verdict::time_limit), "time_limit");
  EXPECT_STREQ(to_string(Verdict::memory_limit), "memory_limit");
  EXPECT_STREQ(to_string(Verdict::output_limit), "output_limit");
  EXPECT_STREQ(to_string(Verdict::security_violation), "security_violation");
  EXPECT_STREQ(to_string(Verdict::internal_error), "internal_error");
}

}  // namespace
}  // namespace glgrade::sandbox
