// Served boxes (sandbox/served.h): one box, one runner process, one child per run. A served run
// must be indistinguishable from a started one, and nothing one run leaves may reach the next:
// a process, a file, shared memory, its output, the server itself.
#include <gtest/gtest.h>

#include <filesystem>

#include "harness.h"
#include "run/pool.h"

namespace glgrade::testing {
namespace {

const std::string kRed = red_square_program();

run::RunnerPool served_pool(double cpu_seconds = 5) {
  sandbox::Policy p;
  p.slot = 30;
  sandbox::Limits l = run::StepLimits().run;
  l.cpu_seconds = cpu_seconds;
  return run::RunnerPool(run::Install::from_build(), p, l, 1, {}, run::Serving::served);
}

// One run in the pool's box (the pool refilled first, as a worker does).
RunOut served_run(run::RunnerPool& pool, const std::map<std::string, std::string>& files,
                  const nlohmann::json& script = nullptr) {
  pool.refill();
  Program p{files, script, true};
  p.pool = &pool;
  return run(p);
}

// How many runs the pool's waiting box has served (-1: none waits): a test of what one run
// leaves for the next must see both in the same box.
int box_runs(run::RunnerPool& pool) {
  std::unique_ptr<run::WarmRunner> w = pool.take();
  if (!w || !w->served) return -1;
  const int n = w->served->served();
  pool.give_back(std::move(w));
  return n;
}

TEST(Served, ARunDrawsAsAStartedOneAndTheBoxServesTheNext) {
  run::RunnerPool pool = served_pool();
  RunOut cold = run(Program{{{"patrat.c", kRed}}, nullptr, true});
  RunOut first = served_run(pool, {{"patrat.c", kRed}});
  RunOut second = served_run(pool, {{"patrat.c", kRed}});
  for (const RunOut* r : {&first, &second}) {
    EXPECT_EQ(r->run.value("runner", ""), "served") << r->run.dump(1);
    EXPECT_EQ(r->run["verdict"], "ok") << r->run.dump(2);
    EXPECT_EQ(r->run["outcome"], "finished");
    EXPECT_EQ(r->run["captures"][0]["sha256"], cold.run["captures"][0]["sha256"]);
    EXPECT_EQ(r->run["trace"], cold.run["trace"]);
  }
  EXPECT_EQ(box_runs(pool), 2);
}

TEST(Served, WhatTccRefusesGetsGccAndItsBuildRunsInTheSameBox) {
  run::RunnerPool pool = served_pool();
  RunOut bad = served_run(pool, {{"patrat.c", "void main(void) { int x = ; }\n"}});
  EXPECT_EQ(bad.run["verdict"], "compile_error");
  EXPECT_EQ(bad.run["compile"].value("compiler", ""), "gcc");
  EXPECT_NE(bad.run["compile"].value("diagnostics", "").find("patrat.c:1:"), std::string::npos);
  EXPECT_EQ(box_runs(pool), 1);  // tcc's try; gcc's build failed, nothing more to run
  RunOut cxx = served_run(pool, {{"patrat.cpp", kRed}});
  EXPECT_EQ(box_runs(pool), 2);
  EXPECT_EQ(cxx.run["compile"].value("compiler", ""), "gcc");
  EXPECT_EQ(cxx.run.value("runner", ""), "served");
  EXPECT_EQ(cxx.run["verdict"], "ok") << cxx.run.dump(2);
  EXPECT_EQ(cxx.frames.at("initial").at(100, 100), (std::array<int, 3>{255, 0, 0}));
}

// Prints every process of the box but init, its parent (a served box's server, or nothing for a
// started runner's: bwrap's init is both) and itself.
const char* kListOthers = R"(
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
int main(void) {
  DIR* d = opendir("/proc"); struct dirent* e; int n = 0;
  while ((e = readdir(d))) {
    long pid = strtol(e->d_name, 0, 10);
    if (pid <= 0 || pid == 1 || pid == getpid() || pid == getppid()) continue;
    printf("other %ld\n", pid); n++;
  }
  printf("others %d\n", n);
  return 0;
}
)";

TEST(Served, AProcessOneRunLeftIsGoneBeforeTheNextRuns) {
  run::RunnerPool pool = served_pool();
  const char* daemon = R"(
#include <stdio.h>
#include <unistd.h>
int main(void) {
  /* A daemon that waits for ever, quietly (sleep() is the virtual clock's: it would spin). */
  if (fork() == 0) { setsid(); if (fork() == 0) { int p[2]; char c; pipe(p); read(p[0], &c, 1); } _exit(0); }
  printf("left one\n");
  return 0;
}
)";
  RunOut first = served_run(pool, {{"daemon.c", daemon}});
  EXPECT_EQ(first.run.value("runner", ""), "served");
  EXPECT_EQ(first.run["verdict"], "ok") << first.run.dump(1);
  EXPECT_NE(first.run.value("stdout", "").find("left one"), std::string::npos) << first.run.dump(1);
  RunOut second = served_run(pool, {{"list.c", kListOthers}});
  EXPECT_EQ(box_runs(pool), 2);
  EXPECT_EQ(second.run.value("stdout", ""), "others 0\n") << second.run.dump(1);
}

TEST(Served, FilesOneRunLeftAreGoneBeforeTheNextRuns) {
  run::RunnerPool pool = served_pool();
  const char* leave = R"(
#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>
int main(void) {
  FILE* f = fopen("/tmp/secret.txt", "w"); fputs("answers", f); fclose(f);
  f = fopen("/tmp/home/.hidden", "w"); fputs("x", f); fclose(f);
  mkdir("/tmp/shut", 0700); f = fopen("/tmp/shut/inside", "w"); fclose(f); chmod("/tmp/shut", 0);
  symlink("/tmp/home", "/tmp/link");
  f = fopen("/dev/shm/segment", "w"); if (f) fclose(f);
  printf("left files\n");
  return 0;
}
)";
  const char* look = R"(
#include <dirent.h>
#include <stdio.h>
#include <string.h>
static void list(const char* dir) {
  DIR* d = opendir(dir); struct dirent* e;
  if (!d) return;
  while ((e = readdir(d))) if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) printf("%s/%s\n", dir, e->d_name);
  closedir(d);
}
int main(void) { list("/tmp"); list("/tmp/home"); list("/dev/shm"); printf("end\n"); return 0; }
)";
  RunOut classic = run(Program{{{"look.c", look}}, nullptr, true});
  RunOut first = served_run(pool, {{"leave.c", leave}});
  EXPECT_NE(first.run.value("stdout", "").find("left files"), std::string::npos) << first.run.dump(1);
  RunOut second = served_run(pool, {{"look.c", look}});
  EXPECT_EQ(box_runs(pool), 2);
  // What a box of its own would have shown.
  EXPECT_EQ(second.run.value("stdout", ""), classic.run.value("stdout", ""));
  EXPECT_EQ(second.run.value("stdout", "").find("secret"), std::string::npos);
}

TEST(Served, WhatOneRunPrintsIsNotTheNextsOutput) {
  run::RunnerPool pool = served_pool();
  const char* chatty = R"(
#include <poll.h>
#include <stdio.h>
#include <unistd.h>
int main(void) {
  /* poll() waits in real time (usleep() is the virtual clock's: it would spin past the cap). */
  if (fork() == 0) { for (;;) { write(1, "late\n", 5); write(2, "late\n", 5); poll(0, 0, 2); } }
  for (int i = 0; i < 1000; i++) printf("line %d of the first run\n", i);
  poll(0, 0, 20);
  return 0;
}
)";
  RunOut first = served_run(pool, {{"chatty.c", chatty}});
  EXPECT_EQ(first.run["verdict"], "ok") << first.run.dump(1);
  EXPECT_NE(first.run.value("stdout", "").find("line 999 of the first run"), std::string::npos);
  RunOut second = served_run(pool, {{"patrat.c", kRed}});
  EXPECT_EQ(box_runs(pool), 2);
  EXPECT_EQ(second.run.value("stdout", ""), "") << second.run.dump(1);
  EXPECT_EQ(second.run.value("stderr", ""), "") << second.run.dump(1);
}

TEST(Served, IpcObjectsThatWouldOutliveARunAreRefused) {
  run::RunnerPool pool = served_pool();
  const char* ipc = R"(
#include <errno.h>
#include <mqueue.h>
#include <fcntl.h>
#include <stdio.h>
#include <sys/ipc.h>
#include <sys/msg.h>
#include <sys/sem.h>
#include <sys/shm.h>
int main(void) {
  int a = shmget(IPC_PRIVATE, 4096, IPC_CREAT | 0600); int ea = errno;
  int b = semget(IPC_PRIVATE, 1, IPC_CREAT | 0600); int eb = errno;
  int c = msgget(IPC_PRIVATE, IPC_CREAT | 0600); int ec = errno;
  printf("%d %d %d %d %d %d\n", a, ea == ENOSYS, b, eb == ENOSYS, c, ec == ENOSYS);
  return 0;
}
)";
  for (bool served : {false, true}) {
    RunOut r = served ? served_run(pool, {{"ipc.c", ipc}}) : run(Program{{{"ipc.c", ipc}}, nullptr, true});
    EXPECT_EQ(r.run["verdict"], "ok") << r.run.dump(1);
    EXPECT_EQ(r.run.value("stdout", ""), "-1 1 -1 1 -1 1\n") << r.run.dump(1);
  }
}

// The server holds the next runs' requests and reports: a child may neither read its memory
// nor take its descriptors.
TEST(Served, TheServerIsNotOpenToItsChildren) {
  run::RunnerPool pool = served_pool();
  const char* peek = R"(
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>
int main(void) {
  char p[64];
  snprintf(p, sizeof p, "/proc/%d/mem", getppid());
  int mem = open(p, O_RDONLY); int em = errno;
  snprintf(p, sizeof p, "/proc/%d/fd", getppid());
  DIR* fds = opendir(p); int ef = errno;
  snprintf(p, sizeof p, "/proc/%d/fd/4", getppid());
  int st = open(p, O_WRONLY); int es = errno;
  printf("mem %d %d fd %d %d status %d %d\n", mem, em == EACCES, fds != 0, ef == EACCES, st, es == EACCES);
  for (int fd = 3; fd < 64; fd++) if (fd != 3 && fcntl(fd, F_GETFD) != -1) printf("open %d\n", fd);
  return 0;
}
)";
  RunOut r = served_run(pool, {{"peek.c", peek}});
  EXPECT_EQ(r.run.value("runner", ""), "served");
  EXPECT_EQ(r.run.value("stdout", ""), "mem -1 1 fd 0 1 status -1 1\n") << r.run.dump(1);
}

// A child that kills its server ends the box under itself: the run is made again in a box of its
// own, which gives what such a program always got, and the pool starts another box.
TEST(Served, AChildThatKillsItsServerIsRunAgainInABoxOfItsOwn) {
  run::RunnerPool pool = served_pool();
  const char* parricide = R"(
#include <signal.h>
#include <stdio.h>
#include <unistd.h>
int main(void) { kill(getppid(), SIGKILL); usleep(100000); printf("still running\n"); return 0; }
)";
  RunOut classic = run(Program{{{"k.c", parricide}}, nullptr, true});
  RunOut r = served_run(pool, {{"k.c", parricide}});
  EXPECT_EQ(r.run.value("runner", ""), "started") << r.run.dump(1);
  EXPECT_EQ(r.run["verdict"], classic.run["verdict"]);
  EXPECT_EQ(r.run.value("stdout", ""), classic.run.value("stdout", ""));
  RunOut next = served_run(pool, {{"patrat.c", kRed}});
  EXPECT_EQ(next.run.value("runner", ""), "served");
  EXPECT_EQ(next.run["verdict"], "ok");
}

TEST(Served, LimitsGiveTheVerdictsOfABoxOfItsOwnAndTheBoxIsReplaced) {
  run::RunnerPool pool = served_pool(1.0);
  const char* spin = "int main(void) { volatile unsigned long i = 0; for (;;) i++; }\n";
  const char* flood = R"(
#include <stdio.h>
int main(void) { for (long i = 0; i < 100000; i++) printf("%0100ld\n", i); return 0; }
)";
  const char* hog = R"(
#include <stdlib.h>
#include <string.h>
int main(void) { for (;;) { char* p = malloc(16 << 20); if (!p) return 3; memset(p, 1, 16 << 20); } }
)";
  RunOut looped = served_run(pool, {{"spin.c", spin}});
  EXPECT_EQ(looped.run["verdict"], "time_limit") << looped.run.dump(1);
  EXPECT_EQ(looped.run.value("runner", ""), "served");
  RunOut flooded = served_run(pool, {{"flood.c", flood}});
  EXPECT_EQ(flooded.run["verdict"], "output_limit") << flooded.run.dump(1);
  // Touching 512 MiB takes more than a second of page faults on a busy machine: its own pool.
  run::RunnerPool roomy = served_pool(5.0);
  RunOut hogged = served_run(roomy, {{"hog.c", hog}});
  EXPECT_EQ(hogged.run["verdict"], "memory_limit") << hogged.run.dump(1);
  EXPECT_EQ(hogged.run.value("runner", ""), "served");
  // Blocked on a pipe nobody writes: no CPU, only wall time (sleep() is the virtual clock's).
  const char* sleeper =
      "#include <unistd.h>\nint main(void) { int p[2]; char c; pipe(p); read(p[0], &c, 1); return 0; }\n";
  pool.refill();
  Program slow{{{"sleep.c", sleeper}}, nullptr, true};
  slow.pool = &pool;
  slow.wall_seconds = 1.0;
  RunOut slept = run(slow);
  EXPECT_EQ(slept.run["verdict"], "time_limit") << slept.run.dump(1);
  EXPECT_EQ(slept.run.value("runner", ""), "served");
  EXPECT_NE(slept.run.value("verdict_detail", "").find("wall time"), std::string::npos);
  RunOut fine = served_run(pool, {{"patrat.c", kRed}});
  EXPECT_EQ(fine.run["verdict"], "ok") << fine.run.dump(1);
  EXPECT_EQ(fine.run.value("runner", ""), "served");
}

TEST(Served, EachRunReadsItsOwnFiles) {
  run::RunnerPool pool = served_pool();
  const char* cat = R"(
#include <stdio.h>
int main(void) { char b[64] = {0}; FILE* f = fopen("data.txt", "r"); if (!f) { printf("no file\n"); return 0; } fgets(b, sizeof b, f); printf("%s", b); return 0; }
)";
  RunOut one = served_run(pool, {{"cat.c", cat}, {"data.txt", "one\n"}});
  RunOut two = served_run(pool, {{"cat.c", cat}, {"data.txt", "two\n"}});
  RunOut none = served_run(pool, {{"cat.c", cat}});
  EXPECT_EQ(one.run.value("stdout", ""), "one\n") << one.run.dump(1);
  EXPECT_EQ(two.run.value("stdout", ""), "two\n") << two.run.dump(1);
  EXPECT_EQ(none.run.value("stdout", ""), "no file\n") << none.run.dump(1);
  EXPECT_EQ(box_runs(pool), 3);
}

// Lab 1's scenes: a served box of glgrade-vrml, started once the first scene asked for one.
TEST(Served, ScenesRenderAsInABoxOfTheirOwn) {
  run::RunnerPool pool = served_pool();
  const std::string scene =
      "#VRML V2.0 utf8\nShape { appearance Appearance { material Material { diffuseColor 1 0 0 } }"
      " geometry Box {} }\n";
  RunOut classic = run(Program{{{"cub.wrl", scene}}, nullptr, true});
  RunOut first = served_run(pool, {{"cub.wrl", scene}});  // none yet: a box of its own
  RunOut second = served_run(pool, {{"cub.wrl", scene}});
  RunOut third = served_run(pool, {{"cub.wrl", scene}});
  EXPECT_EQ(first.run.value("runner", ""), "started");
  for (const RunOut* r : {&second, &third}) {
    EXPECT_EQ(r->run.value("runner", ""), "served") << r->run.dump(1);
    EXPECT_EQ(r->run["verdict"], "ok") << r->run.dump(1);
    EXPECT_EQ(r->run["captures"], classic.run["captures"]);
  }
  std::unique_ptr<run::WarmRunner> w = pool.take_vrml();
  ASSERT_TRUE(w && w->served);
  EXPECT_EQ(w->served->served(), 2);
}

// The server read the last student's request (their file names) and removed the files their
// program left (names it chose: a message) before it forked this child: none of it may be left
// in the memory the next child gets a copy of.
TEST(Served, TheNextChildFindsNothingOfTheLastRunInItsMemory) {
  run::RunnerPool pool = served_pool();
  const char* leave = R"(
#include <stdio.h>
int main(void) {
  char name[128];
  for (int i = 0; i < 300; i++) {
    snprintf(name, sizeof name, "/tmp/zq_first_students_message_for_the_next_program_%d", i);
    FILE* f = fopen(name, "w");
    if (f) fclose(f);
  }
  return 0;
}
)";
  // A long name, so that the next request, shorter, cannot simply cover it.
  RunOut first = served_run(
      pool, {{"zq_first_students_own_name_long_enough_to_outlast_a_shorter_request.c", leave}});
  ASSERT_EQ(first.run["verdict"], "ok") << first.run.dump(1);
  const char* scan = R"(
#include <stdio.h>
#include <string.h>
int main(void) {
  /* The name, made at run time (the literal would be found in this program's own data). */
  char needle[64]; const char* parts[] = {"zq_fi", "rst_stu", "dents"};
  needle[0] = 0; for (int i = 0; i < 3; i++) strcat(needle, parts[i]);
  FILE* maps = fopen("/proc/self/maps", "r"); char line[512]; int found = 0, regions = 0;
  while (fgets(line, sizeof line, maps)) {
    unsigned long a, b; char perms[8];
    if (sscanf(line, "%lx-%lx %7s", &a, &b, perms) != 3 || perms[0] != 'r' || strstr(line, "[vvar")) continue;
    regions++;
    for (const char* p = (const char*)a; p + strlen(needle) <= (const char*)b; p++) {
      p = memchr(p, 'z', (const char*)b - p);
      if (!p || p + strlen(needle) > (const char*)b) break;
      if (p != needle && memcmp(p, needle, strlen(needle)) == 0) found++;
    }
  }
  printf("regions %d found %d\n", regions > 10, found);
  return 0;
}
)";
  RunOut second = served_run(pool, {{"scan.c", scan}});
  EXPECT_EQ(box_runs(pool), 2);
  EXPECT_EQ(second.run.value("stdout", ""), "regions 1 found 0\n") << second.run.dump(1);
}

}  // namespace
}  // namespace glgrade::testing
