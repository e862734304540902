// Runs side by side in one process, as `glgrade check --jobs 2` and the service's workers make
// them: each keeps its own pipes. A pipe closed twice (once by the run, once by its Process)
// closed whichever pipe another thread had opened under that number in between: that run's
// runner saw EOF before its events ("ended before the end of the scenario") or got another
// run's program ("cannot open /box/build/student.so").
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <thread>
#include <vector>

#include "harness.h"
#include "run/pool.h"
#include "run/steps.h"
#include "sandbox/sandbox.h"

namespace glgrade::testing {
namespace {

// The deterministic half of the race: the number send_line freed is the next one a thread opens;
// the Process going away must not close it.
TEST(ConcurrentRunsTest, SendLineLeavesNothingForTheProcessToCloseAgain) {
  sandbox::Spec spec;
  spec.argv = {"/bin/sh", "-c", "read line; echo \"$line\""};
  spec.env = {"PATH=/usr/bin:/bin"};
  spec.stdin_pipe = true;
  sandbox::Policy unsafe;
  unsafe.isolation = sandbox::Isolation::unsafe_none;
  auto proc = sandbox::start(spec, unsafe);
  const int sent_on = proc->stdin_fd();
  ASSERT_GE(sent_on, 0);
  run::send_line(*proc, "program x\n");
  int other[2];
  ASSERT_EQ(::pipe2(other, O_CLOEXEC), 0);
  ASSERT_EQ(other[0], sent_on) << "the lowest free number is the one send_line closed";
  EXPECT_EQ(proc->wait().outputs[0].data, "program x\n");
  proc.reset();
  EXPECT_NE(::fcntl(other[0], F_GETFD), -1) << "another run's pipe was closed under its feet";
  ::close(other[0]);
  ::close(other[1]);
}

TEST(ConcurrentRunsTest, RunsInThreadsOfOneProcessKeepTheirOwnPipes) {
  // The colour tells each program apart; keys make each run need its stdin to the end.
  auto program = [](int k) {
    return aux_program("static int ups;\nvoid CALLBACK up(void) { ++ups; }\n",
                       "glClearColor(0,0,0,1); glClear(GL_COLOR_BUFFER_BIT);\n"
                       "glColor3ub(" + std::to_string(40 * k + 10) + ", ups * 50, 0);\n"
                       "glRectf(50, 50, 150, 150); glFlush();",
                       "auxKeyFunc(AUX_UP, up);");
  };
  const nlohmann::json script = nlohmann::json::parse(R"({"steps": [
      {"key": "UP"}, {"key": "UP"}, {"capture": "after"}, {"key": "ESCAPE"}]})");
  constexpr int kThreads = 4, kRunsEach = 3;
  std::vector<std::vector<RunOut>> out(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      // Each thread keeps a runner waiting, as a service worker does: its stdin stays open
      // for as long as it waits, the pipe another run's second close would take.
      sandbox::Policy policy;
      policy.slot = 100 + run::RunnerPool::kSlots * t;
      run::RunnerPool pool(run::Install::from_build(), policy, run::StepLimits().run, 1);
      for (int i = 0; i < kRunsEach; ++i) {
        pool.refill();
        // Both paths: tcc in the runner (.c) and gcc in the compile box (.cpp).
        const std::string name = (t + i) % 2 ? "patrat.cpp" : "patrat.c";
        Program p{{{name, program(t)}}, script};
        p.sandboxed = true;
        p.pool = i % 2 ? &pool : nullptr;  // a pooled run, then one that starts its own
        out[t].push_back(run(p));
      }
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t)
    for (const RunOut& r : out[t]) {
      ASSERT_EQ(r.run.value("outcome", ""), "finished") << "thread " << t << "\n" << r.run.dump(1);
      EXPECT_EQ(r.frames.at("after").at(100, 100), (std::array<int, 3>{40 * t + 10, 100, 0}))
          << "thread " << t << " drew another run's program";
    }
}

}  // namespace
}  // namespace glgrade::testing
