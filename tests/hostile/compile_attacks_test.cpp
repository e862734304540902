// Compiling is as dangerous as running: these sources attack through the compiler, which runs in
// the same kind of box as the program (gcc from the box's read-only /usr).
#include <gtest/gtest.h>

#include <fstream>

#include "box.h"

namespace glgrade::hostile {
namespace {

using sandbox::Verdict;

Limits compile_limits() {
  Limits l = small_limits();
  l.cpu_seconds = 4;
  l.wall_seconds = 6;
  l.memory_bytes = 512ull << 20;
  l.file_bytes = 64ull << 20;
  return l;
}

std::string host_line(const char* path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(Hostile, IncludeEtcShadow) {
  Box box(150);
  box.write("a.c", "#include \"/etc/shadow\"\n#include \"/etc/passwd\"\nint main(){}\n");
  Result r = box.compile_raw("a.c", {"-o", "a"}, compile_limits());
  EXPECT_EQ(r.verdict, Verdict::runtime_error) << describe(r);
  EXPECT_NE(r.outputs[1].data.find("No such file"), std::string::npos) << describe(r);
  std::string root = host_line("/etc/passwd");  // "root:x:0:0:..." on the host
  ASSERT_FALSE(root.empty());
  EXPECT_EQ(r.outputs[1].data.find(root.substr(0, 10)), std::string::npos) << describe(r);
}

TEST(Hostile, IncludeDevZero) {
  Box box(151);
  box.write("a.c", "#include \"/dev/zero\"\nint main(){}\n");
  Result r = box.compile_raw("a.c", {"-o", "a"}, compile_limits());
  EXPECT_NE(r.verdict, Verdict::ok) << describe(r);
  EXPECT_LT(r.wall_seconds, 7) << describe(r);
  EXPECT_EQ(processes_of_uid(box.uid()), 0);
}

TEST(Hostile, IncbinOfAHostFile) {
  Box box(152);
  box.write("a.c",
            "__asm__(\".section .rodata\\n.global blob\\nblob: .incbin \\\"/etc/shadow\\\"\\n\");\n"
            "int main(){}\n");
  Result r = box.compile_raw("a.c", {"-o", "a"}, compile_limits());
  EXPECT_EQ(r.verdict, Verdict::runtime_error) << describe(r);
  EXPECT_NE(r.outputs[1].data.find("shadow"), std::string::npos) << describe(r);
  EXPECT_FALSE(box.host_file_exists("a"));
}

TEST(Hostile, ExponentialIncludeOfItself) {
  Box box(153);
  // Each level includes itself twice: 2^N expansions until the include depth (200) is reached.
  box.write("a.c",
            "#ifndef D\n#define D\n#endif\n"
            "int x;\n#include __FILE__\n#include __FILE__\n");
  Result r = box.compile_raw("a.c", {"-c", "-o", "a.o"}, compile_limits());
  EXPECT_TRUE(r.verdict == Verdict::time_limit || r.verdict == Verdict::output_limit ||
              r.verdict == Verdict::memory_limit)
      << describe(r);
  EXPECT_LT(r.wall_seconds, 7) << describe(r);
  EXPECT_EQ(processes_of_uid(box.uid()), 0);
}

TEST(Hostile, TemplateRecursion) {
  Box box(154);
  // Two instantiations per level: exponential work below the template depth limit.
  box.write("a.cpp",
            "template <int N> struct F { static const long v = F<N - 1>::v + F<N - 2>::v + "
            "sizeof(F<N-1>) ; };\n"
            "template <> struct F<0> { static const long v = 1; };\n"
            "template <> struct F<1> { static const long v = 1; };\n"
            "template <int N> struct G { enum { v = G<N + 1>::v }; };\n"
            "int main() { return F<60>::v + G<0>::v; }\n");
  Result r = box.compile_raw("a.cpp", {"-c", "-o", "a.o"}, compile_limits());
  EXPECT_NE(r.verdict, Verdict::ok) << describe(r);
  EXPECT_LT(r.wall_seconds, 7) << describe(r);
}

TEST(Hostile, OneGibInitialisedArray) {
  Box box(155);
  box.write("a.c", "char big[1 << 30] = {1};\nint main() { return big[5]; }\n");
  Result r = box.compile_raw("a.c", {"-o", "a"}, compile_limits());
  // The assembler's object file hits RLIMIT_FSIZE; gcc reports its SIGXFSZ and fails.
  EXPECT_EQ(r.verdict, Verdict::runtime_error) << describe(r);
  EXPECT_NE(r.outputs[1].data.find("File size limit exceeded"), std::string::npos) << describe(r);
  EXPECT_LT(r.wall_seconds, 7) << describe(r);
  // The host's work directory holds nothing beyond the file-size limit.
  std::string err;
  for (const char* name : {"a", "a.o"}) {
    std::ifstream in(box.host_dir() + "/" + name, std::ios::ate | std::ios::binary);
    if (in) EXPECT_LE(static_cast<long>(in.tellg()), 64l << 20);
  }
}

// The constructor of a linked object runs at load: in the box, under the same rules.
TEST(Hostile, ConstructorTrick) {
  Box box(156);
  box.compile("ctor", R"(
#include <stdio.h>
#include <sys/socket.h>
__attribute__((constructor)) static void early(void) {
  FILE* f = fopen("/etc/shadow", "r");
  printf("shadow %s\n", f ? "read" : "hidden");
  fflush(stdout);
  socket(AF_INET, SOCK_STREAM, 0);
}
int main() { printf("main\n"); return 0; })");
  Result r = box.run("ctor");
  EXPECT_EQ(r.verdict, Verdict::security_violation) << describe(r);
  EXPECT_EQ(r.outputs[0].data, "shadow hidden\n");
}

// The program cannot choose its environment: LD_PRELOAD set by the host's caller does not reach
// the box unless the spec names it.
TEST(Hostile, LdPreloadFromTheHostEnvironment) {
  Box box(157);
  box.compile("env", R"(
#include <stdio.h>
#include <stdlib.h>
int main() { const char* p = getenv("LD_PRELOAD"); printf("%s\n", p ? p : "none"); return 0; })");
  ::setenv("LD_PRELOAD", "/tmp/evil.so", 1);
  Result r = box.run("env");
  ::unsetenv("LD_PRELOAD");
  EXPECT_EQ(r.verdict, Verdict::ok) << describe(r);
  EXPECT_EQ(r.outputs[0].data, "none\n");
}

}  // namespace
}  // namespace glgrade::hostile
