// Sandbox overhead: the same compile + run of a small GL program, unsandboxed (unsafe_none) and
// sandboxed, interleaved in one run; medians and their ratio (goal <= 1.3).
//
//   glgrade_bench_sandbox [iterations=7]
//   glgrade_bench_sandbox --find-limits   address-space limits at which llvmpipe still renders
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "gl_program.h"
#include "sandbox/sandbox.h"

using namespace glgrade::sandbox;

namespace {

std::string g_dir;

Spec compile_spec(bool boxed) {
  Spec s;
  std::string d = boxed ? "/work" : g_dir;
  s.argv = {"/usr/bin/gcc", "-O1", d + "/gl.c", "-o", d + "/gl", "-lOSMesa", "-lGLU", "-lGL"};
  s.env = {"PATH=/usr/bin:/bin", "LANG=C"};
  s.binds = {{g_dir, "/work", true}};
  s.cwd = boxed ? "/work" : "/";
  s.limits.cpu_seconds = 30;
  s.limits.wall_seconds = 60;
  s.limits.memory_bytes = 1ull << 30;
  return s;
}

Spec run_spec(bool boxed, const std::vector<std::string>& extra_env = {}) {
  Spec s;
  s.argv = {(boxed ? std::string("/work") : g_dir) + "/gl", "10"};
  s.env = {"PATH=/usr/bin:/bin", "LP_NUM_THREADS=2", "MESA_SHADER_CACHE_DISABLE=true",
           "MALLOC_ARENA_MAX=2", "HOME=/tmp"};
  for (const auto& e : extra_env) {
    auto key = e.substr(0, e.find('=') + 1);
    std::erase_if(s.env, [&](const std::string& x) { return x.rfind(key, 0) == 0; });
    if (e.back() != '=') s.env.push_back(e);
  }
  s.binds = {{g_dir, "/work", false}};
  s.cwd = "/";
  s.limits.cpu_seconds = 30;
  s.limits.wall_seconds = 60;
  s.limits.memory_bytes = 1ull << 30;
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void require_ok(const Result& r, const char* what) {
  if (r.verdict == Verdict::ok) return;
  std::fprintf(stderr, "%s failed: %s (%s)\n%s\n", what, to_string(r.verdict), r.detail.c_str(),
               r.outputs.size() > 1 ? r.outputs[1].data.c_str() : "");
  std::exit(1);
}

int find_limits() {
  // Unsandboxed runs carry RLIMIT_AS = memory_bytes: bisect the smallest that still renders.
  Policy unsafe{Isolation::unsafe_none, 0};
  require_ok(run(compile_spec(false), unsafe), "compile");
  std::string expected = run(run_spec(false), unsafe).outputs[0].data;
  for (const char* arena : {"MALLOC_ARENA_MAX=", "MALLOC_ARENA_MAX=2"}) {
    for (const char* threads : {"LP_NUM_THREADS=2", "LP_NUM_THREADS=8"}) {
      uint64_t lo = 16, hi = 4096;  // MiB
      while (lo + 8 < hi) {
        uint64_t mid = (lo + hi) / 2;
        Spec s = run_spec(false, {arena, threads});
        s.limits.memory_bytes = mid << 20;
        s.limits.wall_seconds = 5;  // under a too-small limit llvmpipe may hang instead of dying
        Result r = run(s, unsafe);
        bool fine = r.verdict == Verdict::ok && r.outputs[0].data == expected;
        (fine ? hi : lo) = mid;
      }
      std::printf("%-20s %-18s renders with RLIMIT_AS >= %4llu MiB\n",
                  arena[17] ? arena : "MALLOC_ARENA_MAX unset", threads,
                  static_cast<unsigned long long>(hi));
    }
  }
  Spec s = run_spec(true);
  Result r = run(s, Policy{Isolation::sandboxed, 900});
  std::printf("sandboxed (cgroup memory): peak %llu MiB, %d tasks at most\n",
              static_cast<unsigned long long>(r.peak_memory_bytes >> 20), r.peak_tasks);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  char tmpl[] = "/tmp/glgrade-bench-XXXXXX";
  g_dir = ::mkdtemp(tmpl);
  ::chmod(g_dir.c_str(), 0777);
  std::ofstream(g_dir + "/gl.c") << kGlProgram;
  struct Cleanup {
    ~Cleanup() { std::filesystem::remove_all(g_dir); }
  } cleanup;
  if (argc > 1 && std::strcmp(argv[1], "--find-limits") == 0) return find_limits();
  int iterations = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  if (std::string why = check_available(); !why.empty()) {
    std::fprintf(stderr, "sandbox unavailable: %s\n", why.c_str());
    return 1;
  }
  Policy unsafe{Isolation::unsafe_none, 0}, boxed{Isolation::sandboxed, 900};
  std::vector<double> cu, cb, ru, rb, total_u, total_b, cpu_u, cpu_b;
  std::string hash_u, hash_b;
  for (int i = 0; i < iterations + 1; ++i) {  // the first round warms the page cache
    for (bool sandboxed : {false, true}) {
      Result c = run(compile_spec(sandboxed), sandboxed ? boxed : unsafe);
      require_ok(c, "compile");
      Result r = run(run_spec(sandboxed), sandboxed ? boxed : unsafe);
      require_ok(r, "run");
      (sandboxed ? hash_b : hash_u) = r.outputs[0].data;
      if (i == 0) continue;
      (sandboxed ? cb : cu).push_back(c.wall_seconds);
      (sandboxed ? rb : ru).push_back(r.wall_seconds);
      (sandboxed ? total_b : total_u).push_back(c.wall_seconds + r.wall_seconds);
      (sandboxed ? cpu_b : cpu_u).push_back(c.cpu_seconds + r.cpu_seconds);
    }
  }
  std::printf("iterations: %d (medians of wall seconds)\n", iterations);
  std::printf("compile   unsafe %.3f  sandboxed %.3f  ratio %.3f\n", median(cu), median(cb),
              median(cb) / median(cu));
  std::printf("run       unsafe %.3f  sandboxed %.3f  ratio %.3f\n", median(ru), median(rb),
              median(rb) / median(ru));
  std::printf("total     unsafe %.3f  sandboxed %.3f  ratio %.3f  (goal <= 1.3)\n",
              median(total_u), median(total_b), median(total_b) / median(total_u));
  std::printf("cpu       unsafe %.3f  sandboxed %.3f\n", median(cpu_u), median(cpu_b));
  std::printf("frame hash unsafe %s          sandboxed %s", hash_u.c_str(), hash_b.c_str());
  std::printf("identical rendering: %s\n", hash_u == hash_b ? "yes" : "NO");
  return hash_u == hash_b ? 0 : 1;
}
