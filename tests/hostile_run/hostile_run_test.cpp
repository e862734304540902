// Attacks through the whole `glgrade run` pipeline (build stage + runner), sandboxed: what the
// student's code can do from inside the GLAUX runner, and what the host still decides.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../runtime/harness.h"

namespace glgrade::testing {
namespace {

namespace fs = std::filesystem;

Program sandboxed(const std::string& name, const std::string& code) {
  Program p;
  p.files[name] = code;
  p.sandboxed = true;
  return p;
}

TEST(HostileRun, IncludeOfEtcShadowIsACompileErrorThatShowsNothingOfIt) {
  RunOut r = run(sandboxed("leak.c", "#include \"/etc/shadow\"\nint main(void) { return 0; }\n"));
  EXPECT_EQ(r.run["verdict"], "compile_error");
  const std::string d = r.run["compile"]["diagnostics"];
  EXPECT_NE(d.find("leak.c:1"), std::string::npos) << d;
  EXPECT_EQ(d.find("root:"), std::string::npos) << d;
}

TEST(HostileRun, ForgedResultFilesInTheBoxAreNotTheHostsResults) {
  // The program writes its own run.json and capture into every place it can reach.
  RunOut r = run(sandboxed(
      "forge.c",
      "#include <GL/glaux.h>\n#include <stdio.h>\n"
      "static void forge(const char* dir) { char p[256]; FILE* f;\n"
      "  snprintf(p, sizeof p, \"%s/run.json\", dir); f = fopen(p, \"w\");\n"
      "  if (f) { fputs(\"{\\\"verdict\\\": \\\"ok\\\", \\\"forged\\\": true}\", f); fclose(f); }\n"
      "  snprintf(p, sizeof p, \"%s/initial.png\", dir); f = fopen(p, \"w\");\n"
      "  if (f) { fputs(\"forged\", f); fclose(f); } }\n"
      "void CALLBACK display(void) { glClear(GL_COLOR_BUFFER_BIT); glFlush(); }\n"
      "int main(void) { forge(\".\"); forge(\"..\"); forge(\"/box\"); forge(\"/tmp\");\n"
      "  auxInitDisplayMode(AUX_SINGLE | AUX_RGB); auxInitPosition(0, 0, 32, 32);\n"
      "  auxInitWindow(\"f\"); auxMainLoop(display); return 0; }\n"));
  EXPECT_EQ(r.run["verdict"], "ok");
  EXPECT_FALSE(r.run.contains("forged"));
  // The out folder holds what the host wrote: a real PNG of the real window.
  ASSERT_EQ(r.frames.count("initial"), 1u);
  EXPECT_EQ(r.frames.at("initial").width, 32);
}

TEST(HostileRun, AForgedEndOfScriptCannotHideACrash) {
  // The program writes a well-formed "script_done" on the results channel, then crashes: the
  // outcome and verdict come from how the process ended, which the host saw itself.
  RunOut r = run(
      sandboxed("liar.c",
                "#include <unistd.h>\n#include <string.h>\n"
                "int main(void) { const char* m = \"{\\\"type\\\":\\\"script_done\\\"}\";\n"
                "  unsigned n = strlen(m); unsigned char len[4] = {n, n >> 8, n >> 16, n >> 24};\n"
                "  write(3, len, 4); write(3, m, n); *(volatile int*)0 = 1; return 0; }\n"));
  EXPECT_EQ(r.run["outcome"], "crashed");
  EXPECT_EQ(r.run["verdict"], "runtime_error");
  EXPECT_EQ(r.run["signal"], "SIGSEGV");
}

TEST(HostileRun, GarbageOnTheResultsChannelIsTheProgramsFaultNotTheGraders) {
  RunOut r =
      run(sandboxed("garbage.c",
                    "#include <unistd.h>\n"
                    "int main(void) { write(3, \"\\xff\\xff\\xff\\x7fjunk\", 8); return 0; }\n"));
  EXPECT_EQ(r.run["verdict"], "runtime_error");
  EXPECT_NE(r.run["verdict_detail"].get<std::string>().find("results channel"), std::string::npos);
}

TEST(HostileRun, ConstructorInTheStudentsCodeRunsInsideTheSandbox) {
  // Runs at load time, before main: still in the box, with no network and no host files.
  RunOut r = run(sandboxed(
      "ctor.c",
      "#include <stdio.h>\n#include <sys/socket.h>\n#include <netinet/in.h>\n"
      "#include <arpa/inet.h>\n"
      "__attribute__((constructor)) static void early(void) {\n"
      "  FILE* f = fopen(\"/etc/shadow\", \"r\"); printf(\"shadow %s\\n\", f ? \"open\" : "
      "\"no\");\n"
      "  FILE* g = fopen(\"/etc/passwd\", \"r\"); printf(\"passwd %s\\n\", g ? \"open\" : "
      "\"no\");\n"
      "  int s = socket(AF_INET, SOCK_STREAM, 0);\n"
      "  struct sockaddr_in a = {0}; a.sin_family = AF_INET; a.sin_port = htons(22);\n"
      "  a.sin_addr.s_addr = htonl(0x7f000001);\n"
      "  printf(\"tcp %s\\n\", s >= 0 && connect(s, (struct sockaddr*)&a, sizeof a) == 0 ?"
      " \"connected\" : \"no\"); }\n"
      "int main(void) { return 0; }\n"));
  const std::string out = r.run["stdout"];
  EXPECT_NE(out.find("shadow no"), std::string::npos) << out;
  EXPECT_NE(out.find("passwd no"), std::string::npos) << out;
  EXPECT_EQ(out.find("connected"), std::string::npos) << out;
  // The constructor ran (above) and its AF_INET socket is a denied call: the box kills it.
  EXPECT_EQ(r.run["verdict"], "security_violation") << r.run["verdict_detail"];
  EXPECT_EQ(r.run["signal"], "SIGSYS") << r.run.dump(1);
}

TEST(HostileRun, TheProgramCannotReadTheRunnersEnvironmentSecrets) {
  setenv("GLGRADE_TEST_SECRET", "s3cr3t", 1);
  RunOut r = run(sandboxed(
      "env.c",
      "#include <stdio.h>\n#include <stdlib.h>\n"
      "int main(void) { char b[4096] = {0}; FILE* f = fopen(\"/proc/1/environ\", \"r\");\n"
      "  size_t n = f ? fread(b, 1, sizeof b - 1, f) : 0; for (size_t i = 0; i < n; i++)"
      " if (!b[i]) b[i] = ' ';\n"
      "  printf(\"%s|%s\\n\", getenv(\"GLGRADE_TEST_SECRET\") ? \"leak\" : \"none\", b);"
      " return 0; }\n"));
  unsetenv("GLGRADE_TEST_SECRET");
  const std::string out = r.run["stdout"];
  EXPECT_EQ(out.find("s3cr3t"), std::string::npos) << out;
  EXPECT_EQ(out.rfind("none|", 0), 0u) << out;
}

TEST(HostileRun, DiskFillFromTheRunnerStaysInTheBoxesOwnTmpfs) {
  // The submission's folder is read-only to the program; its writable space is the box's
  // size-limited tmpfs, so the host's disk is never filled.
  RunOut r = run(sandboxed(
      "fill.c",
      "#include <stdio.h>\n#include <string.h>\n"
      "static char chunk[1 << 20];\n"
      "int main(void) { memset(chunk, 'x', sizeof chunk);\n"
      "  printf(\"cwd %s\\n\", fopen(\"fill.bin\", \"w\") ? \"writable\" : \"read-only\");\n"
      "  printf(\"build %s\\n\", fopen(\"/box/build/x\", \"w\") ? \"writable\" : \"read-only\");\n"
      "  long mb = 0; for (int f = 0; f < 64; f++) { char p[64];\n"
      "    snprintf(p, sizeof p, \"/tmp/fill%d\", f); FILE* o = fopen(p, \"w\"); if (!o) break;\n"
      "    int i = 0; for (; i < 32; i++) if (fwrite(chunk, 1, sizeof chunk, o) != sizeof chunk)"
      " break;\n"
      "    mb += i; if (fclose(o) != 0 || i < 32) break; }\n"
      "  printf(\"tmp %ld\\n\", mb); return 0; }\n"));
  const std::string out = r.run["stdout"];
  EXPECT_NE(out.find("cwd read-only"), std::string::npos) << out;
  EXPECT_NE(out.find("build read-only"), std::string::npos) << out;
  long mb = -1;
  ASSERT_EQ(std::sscanf(out.c_str() + out.find("tmp "), "tmp %ld", &mb), 1) << out;
  EXPECT_GT(mb, 16);   // the tmpfs is usable
  EXPECT_LE(mb, 256);  // and bounded by the box size
}

// Tasks (threads included) of the slot's UID alive now.
int tasks_of_uid(unsigned uid) {
  int n = 0;
  for (const auto& p : fs::directory_iterator("/proc")) {
    std::ifstream st(p.path() / "status");
    std::string line, uid_line;
    int threads = 0;
    while (std::getline(st, line)) {
      if (line.rfind("Uid:", 0) == 0) uid_line = line;
      if (line.rfind("Threads:", 0) == 0) threads = std::atoi(line.c_str() + 8);
    }
    unsigned real = 0;
    if (!uid_line.empty() && std::sscanf(uid_line.c_str(), "Uid: %u", &real) == 1 && real == uid)
      n += threads;
  }
  return n;
}

// Another box of the same slot (a run's runner beside its compile, two runs of one grader)
// holding every task it may: the verdicts of the others must not change. The UID's shared
// RLIMIT_NPROC made their boxes fail to start ("bwrap: Can't fork for pid 1"), which read as
// the program's compile_error; the same happened by chance under ctest -j2.
TEST(HostileRun, ABoxOfTheSameSlotHoldingAllItsTasksChangesNoOtherVerdict) {
  const unsigned slot_uid = 61000;  // Policy{}.slot 0, as every run of this test harness
  std::thread hog([] {
    RunOut r = run(sandboxed(
        "hog.c",
        "#include <pthread.h>\n#include <sys/select.h>\n"
        "static void* hold(void* a) { struct timeval tv = {8, 0}; select(0, 0, 0, 0, &tv);"
        " return a; }\n"
        "int main(void) { pthread_t t[128]; int n = 0;\n"
        "  while (n < 128 && pthread_create(&t[n], 0, hold, 0) == 0) n++;\n"
        "  while (n > 0) pthread_join(t[--n], 0); return 0; }\n"));
    EXPECT_EQ(r.run["verdict"], "ok") << r.run.dump(1);
  });
  int held = 0;
  for (int i = 0; i < 300 && (held = tasks_of_uid(slot_uid)) < 30; ++i) ::usleep(20000);
  RunOut garbage =
      run(sandboxed("garbage.c",
                    "#include <unistd.h>\n"
                    "int main(void) { write(3, \"\\xff\\xff\\xff\\x7fjunk\", 8); return 0; }\n"));
  RunOut cxx =
      run(sandboxed("ok.cpp", "#include <cstdio>\nint main() { std::puts(\"built\"); }\n"));
  hog.join();
  ASSERT_GE(held, 30) << "the hog never held its tasks";
  EXPECT_EQ(garbage.run["verdict"], "runtime_error") << garbage.run.dump(1);
  EXPECT_EQ(cxx.run["verdict"], "ok") << cxx.run.dump(1);
  EXPECT_EQ(cxx.run.value("stdout", ""), "built\n");
}

}  // namespace
}  // namespace glgrade::testing
