#include "steps.h"

#include <filesystem>

namespace glgrade::run {
namespace fs = std::filesystem;

View view_for(const sandbox::Policy& p, const std::string& work, const Install& in) {
  if (p.isolation == sandbox::Isolation::unsafe_none)
    return {work, in.runtime_dir, in.include_dir, in.vrml_renderer};
  return {"/box", "/glgrade/runtime", "/glgrade/include", "/glgrade/vrml/glgrade-vrml"};
}

sandbox::Spec base_spec(const View& v, const std::string& work, const Install& in, Writes w,
                        const sandbox::Policy& p) {
  sandbox::Spec s;
  s.binds = {{work, "/box", false, /*private_folder=*/true}};
  if (w == Writes::build_folder) s.binds.push_back({work + "/build", "/box/build", true});
  s.binds.push_back({in.runtime_dir, "/glgrade/runtime", false});
  s.binds.push_back({in.include_dir, "/glgrade/include", false});
  if (!in.vrml_renderer.empty())
    s.binds.push_back({fs::path(in.vrml_renderer).parent_path().string(), "/glgrade/vrml", false});
  s.env = {"PATH=/usr/bin:/bin", "LANG=C.UTF-8", "LC_ALL=C.UTF-8",
           // llvmpipe: rasterise on the program's own thread (deterministic, few threads),
           // no shader cache on disk, small malloc arenas (it dies under a tight address space).
           // GALLIVM_PERF=nopt skips LLVM's IR passes on each shader variant: the JIT was most of
           // a lab program's run (65 -> 42 ms for patrat.c), and all 71 reference C programs
           // draw byte-identical frames with and without it (bench/run/README.md).
           "LP_NUM_THREADS=0", "MESA_SHADER_CACHE_DISABLE=true", "GALLIUM_DRIVER=llvmpipe",
           "GALLIVM_PERF=nopt", "MALLOC_ARENA_MAX=2"};
  // Sandboxed, the sandbox puts HOME and TMPDIR on the box's tmpfs; unsandboxed they are ours.
  if (p.isolation == sandbox::Isolation::unsafe_none) {
    s.env.push_back("HOME=" + v.box + "/home");
    s.env.push_back("TMPDIR=" + v.box + "/tmp");
  }
  return s;
}

void send_line(sandbox::Process& to, const std::string& line) {
  sandbox::write_to_step(to.stdin_fd(), line);  // a runner already gone says so in its result
  to.close_stdin();
}

sandbox::Spec runner_spec(const View& v, const std::string& work, const Install& in,
                          const sandbox::Policy& p, const sandbox::Limits& limits,
                          const sandbox::ShaderCache& shaders) {
  sandbox::Spec spec = base_spec(v, work, in, Writes::nothing, p);
  spec.limits = limits;
  spec.shader_cache = shaders;
  // malloc's large blocks and heap in transparent huge pages (madvise): llvmpipe's colour,
  // depth and texture buffers then fault in 2 MiB at a time instead of 4 KiB. A page fault is
  // dear in a virtual machine (~10 us here); a lab run took 8 900 of them: 17% of a runner's
  // CPU, 24% of glgrade-vrml's (bench/README.md). Frames are the same.
  spec.env.push_back("GLIBC_TUNABLES=glibc.malloc.hugetlb=1");
  spec.cwd = v.box + "/src";
  spec.outputs = {{1, kProgramOutputCap}, {2, kProgramOutputCap}, {3, kResultsCap}};
  return spec;
}

}  // namespace glgrade::run
