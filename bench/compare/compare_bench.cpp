// Benchmark of the comparison on 800x600 pairs, single thread, in process, beside
// cv::quality::QualitySSIM and ImageMagick `compare -metric AE`. Prints medians and ratios
// measured in the same run; see docs/compare.md for recorded figures.
#include <fcntl.h>
#include <malloc.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/quality.hpp>
#include <string>
#include <vector>

#include "harness/compare/compare.h"
#include "harness/compare/deviation.h"
#include "harness/compare/evidence_io.h"
#include "harness/compare/flip.h"
#include "harness/compare/image_io.h"
#include "harness/compare/shape.h"
#include "harness/compare/ssim.h"
#include "scene.h"

namespace gc = glgrade::compare;
using Clock = std::chrono::steady_clock;

namespace {

// Medians of wall-clock time and of CPU time: on a machine shared with other builds the wall
// clock also counts the time the run waited for a core, the CPU time much less so.
struct Timing {
  double wall = 0, cpu = 0;  // ms
};

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double thread_cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

Timing median_ms(const std::function<void()>& f, int reps) {
  f();  // warm caches and lazily built tables
  std::vector<double> wall, cpu;
  for (int i = 0; i < reps; ++i) {
    const auto a = Clock::now();
    const double c = thread_cpu_ms();
    f();
    cpu.push_back(thread_cpu_ms() - c);
    wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - a).count());
  }
  return {median(wall), median(cpu)};
}

extern "C" char** environ;

// Runs argv with stdout and stderr to /dev/null; no shell, so only the program's own start-up
// is measured. Returns the child's CPU time (user + system), ms.
double run_quiet(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid;
  double cpu = 0;
  if (posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ) != 0) {
    std::perror(args[0]);
  } else {
    int status;
    rusage ru{};
    wait4(pid, &status, 0, &ru);
    cpu = (ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 +
          (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-3;
  }
  posix_spawn_file_actions_destroy(&fa);
  return cpu;
}

// Medians of process runs, interleaved (one run of each command per round) so a burst of load
// from the machine's other users hits every command alike.
std::vector<Timing> process_medians(const std::vector<std::vector<std::string>>& cmds, int reps) {
  std::vector<std::vector<double>> wall(cmds.size()), cpu(cmds.size());
  for (int i = -1; i < reps; ++i) {  // round -1 warms the page cache
    for (size_t c = 0; c < cmds.size(); ++c) {
      const auto a = Clock::now();
      const double child_cpu = run_quiet(cmds[c]);
      if (i < 0) continue;
      wall[c].push_back(std::chrono::duration<double, std::milli>(Clock::now() - a).count());
      cpu[c].push_back(child_cpu);
    }
  }
  std::vector<Timing> out;
  for (size_t c = 0; c < cmds.size(); ++c) out.push_back({median(wall[c]), median(cpu[c])});
  return out;
}

struct Row {
  std::string name;
  Timing t;
};

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 25;
  const int proc_reps = argc > 2 ? std::atoi(argv[2]) : 7;
  cv::setNumThreads(1);  // honest single-thread figures for every in-process row

  const cv::Mat ref = gc::bench::render_scene({});
  const cv::Mat typical = gc::bench::render_scene({3, 0, true, true});
  cv::Mat dense = ref.clone(), noise(ref.size(), CV_8UC4);
  cv::RNG rng(1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 7);
  cv::add(ref, noise, dense);  // every pixel changes a little: no tile can be skipped

  gc::Settings quiet;
  quiet.evidence = false;
  gc::Settings loud;

  const cv::Mat near = gc::bench::render_scene({0, 0, false, false, 0.1});

  std::vector<Row> rows;
  auto add = [&](const std::string& n, Timing t) { rows.push_back({n, t}); };
  cv::Mat ref_rgb, typ_rgb;
  cv::cvtColor(ref, ref_rgb, cv::COLOR_RGBA2RGB);
  cv::cvtColor(typical, typ_rgb, cv::COLOR_RGBA2RGB);
  // Twice: with glibc's default malloc, whose trimming makes big temporaries page-fault on
  // every call (expensive on this VM), and with the heap kept (what a long-lived grader sets).
  for (int pass = 0; pass < 2; ++pass) {
    const std::string tag = pass == 0 ? " [default malloc]" : " [heap kept]";
    if (pass == 1) {
      mallopt(M_MMAP_THRESHOLD, 64 << 20);
      mallopt(M_TRIM_THRESHOLD, 256 << 20);
    }
    add("glgrade all metrics, typical pair" + tag,
        median_ms([&] { gc::compare_images(ref, typical, quiet); }, reps));
    add("glgrade all metrics, near-match pair (AA only)" + tag,
        median_ms([&] { gc::compare_images(ref, near, quiet); }, reps));
    add("glgrade all metrics, identical pair" + tag,
        median_ms([&] { gc::compare_images(ref, ref, quiet); }, reps));
    add("glgrade all metrics, dense pair (noise everywhere)" + tag,
        median_ms([&] { gc::compare_images(ref, dense, quiet); }, reps));
    add("glgrade all metrics + evidence, typical pair" + tag,
        median_ms([&] { gc::compare_images(ref, typical, loud); }, reps));
    add("glgrade SSIM alone, whole frame" + tag,
        median_ms([&] { gc::ssim_rgb(ref, typical); }, reps));
    add("cv::quality::QualitySSIM::compute, typical pair" + tag,
        median_ms([&] { cv::quality::QualitySSIM::compute(ref_rgb, typ_rgb, cv::noArray()); },
                  std::max(5, reps / 3)));
  }
  // Parts of the typical pair, heap kept.
  const gc::DeviationResult dev =
      gc::deviation_compare(ref, typical, quiet.threshold, 1, false, {});
  add("  part: shift-tolerant mismatch",
      median_ms([&] { gc::deviation_compare(ref, typical, quiet.threshold, 1, false, {}); }, reps));
  const cv::Mat fr = gc::foreground_mask(ref, {25, 25, 40}, 24, {});
  const cv::Mat fs = gc::foreground_mask(typical, {25, 25, 40}, 24, {});
  add("  part: offset estimate", median_ms([&] { gc::estimate_offset(fr, fs, 32); }, reps));
  const Timing ssim_typical = median_ms([&] { gc::ssim_rgb(ref, typical, dev.changed); }, reps);
  add("  part: SSIM, changed tiles only", ssim_typical);
  add("  part: FLIP, changed tiles only",
      median_ms([&] { gc::flip_ldr(ref, typical, 67, dev.changed, false); }, reps));
  add("  part: FLIP, whole frame",
      median_ms([&] { gc::flip_ldr(ref, typical, 67, {}, false); }, reps));

  const auto dir = std::filesystem::temp_directory_path() / "glgrade-compare-bench";
  std::filesystem::create_directories(dir);
  const std::string a = (dir / "ref.png").string(), b = (dir / "sub.png").string();
  const std::string t = (dir / "tiny.png").string();
  gc::save_png(a, ref);
  gc::save_png(b, typical);
  gc::save_png(t, cv::Mat(1, 1, CV_8UC4, cv::Scalar(0, 0, 0, 255)));
  // The grader reads frames and writes evidence in-process, several per image criterion.
  add("read two 800x600 PNGs (load_rgba8)", median_ms(
                                                [&] {
                                                  gc::load_rgba8(a);
                                                  gc::load_rgba8(b);
                                                },
                                                reps));
  const gc::Comparison loud_typical = gc::compare_images(ref, typical, loud);
  add("write the typical pair's 4 evidence PNGs (write_evidence)",
      median_ms([&] { gc::write_evidence((dir / "ev").string(), loud_typical.evidence); }, reps));

  setenv("MAGICK_THREAD_LIMIT", "1", 1);
  setenv("OPENCV_FOR_THREADS_NUM", "1", 1);
  const std::vector<std::string> magick = {"compare", "-metric", "AE"};
  auto with = [](std::vector<std::string> v, std::initializer_list<std::string> more) {
    v.insert(v.end(), more);
    return v;
  };
  const std::string ev = (dir / "ev-cli").string();
  const std::vector<std::pair<std::string, std::vector<std::string>>> procs = {
      {"ImageMagick compare -metric AE, process, 1x1 PNGs (fixed cost)",
       with(magick, {t, t, "null:"})},
      {"glgrade-compare, process, 1x1 PNGs (fixed cost)", {GLGRADE_COMPARE_EXE, t, t}},
      {"glgrade compare (through the glgrade front), 1x1 PNGs", {GLGRADE_EXE, "compare", t, t}},
      {"ImageMagick compare -metric AE, process, PNG pair", with(magick, {a, b, "null:"})},
      {"glgrade-compare, process, PNG pair", {GLGRADE_COMPARE_EXE, a, b}},
      {"glgrade-compare, process, PNG pair, --out (4 evidence PNGs)",
       {GLGRADE_COMPARE_EXE, a, b, "--out", ev}},
  };
  std::vector<std::vector<std::string>> cmds;
  for (const auto& p : procs) cmds.push_back(p.second);
  const std::vector<Timing> proc_ms = process_medians(cmds, proc_reps);
  for (size_t i = 0; i < procs.size(); ++i) add(procs[i].first, proc_ms[i]);
  std::filesystem::remove_all(dir);

  std::printf("800x600 RGBA8, single thread, medians of %d in-process / %d process runs\n", reps,
              proc_reps);
  std::printf("%-68s %10s %10s %12s\n", "case", "median ms", "cpu ms", "x row 1");
  const double all_typical = rows[0].t.wall;
  for (const Row& r : rows)
    std::printf("%-68s %10.2f %10.2f %12.2f\n", r.name.c_str(), r.t.wall, r.t.cpu,
                r.t.wall / all_typical);
  auto find = [&](const std::string& n) {
    for (const Row& r : rows)
      if (r.name == n) return r.t;
    return Timing{};
  };
  for (const char* tag : {" [default malloc]", " [heap kept]"}) {
    const double q =
        find(std::string("cv::quality::QualitySSIM::compute, typical pair") + tag).wall;
    std::printf("QualitySSIM / glgrade SSIM%s: %.1fx whole frame, %.1fx changed tiles\n", tag,
                q / find(std::string("glgrade SSIM alone, whole frame") + tag).wall,
                q / ssim_typical.wall);
  }
  const Timing typ = find("glgrade all metrics, typical pair [heap kept]"),
               near_match = find("glgrade all metrics, near-match pair (AA only) [heap kept]");
  std::printf(
      "goal: all metrics <= 15 ms; typical pair %.2f ms (cpu %.2f), near-match %.2f ms (cpu "
      "%.2f) [heap kept]\n",
      typ.wall, typ.cpu, near_match.wall, near_match.cpu);
  std::printf(
      "goal: process start <= 30 ms; glgrade-compare %.2f ms, glgrade compare %.2f ms on 1x1 "
      "PNGs: %.2fx and %.2fx ImageMagick's compare (%.2f ms); on the pair %.2fx\n",
      proc_ms[1].wall, proc_ms[2].wall, proc_ms[1].wall / proc_ms[0].wall,
      proc_ms[2].wall / proc_ms[0].wall, proc_ms[0].wall, proc_ms[4].wall / proc_ms[3].wall);
  std::printf("  (cpu: %.2f, %.2f and ImageMagick %.2f ms)\n", proc_ms[1].cpu, proc_ms[2].cpu,
              proc_ms[0].cpu);
  return 0;
}
