// Benchmark of the comparison on 800x600 pairs, single thread, in process, beside
// cv::quality::QualitySSIM and ImageMagick `compare -metric AE`. Prints medians and ratios
// measured in the same run; see docs/compare.md for recorded figures.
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
#include "harness/compare/flip.h"
#include "harness/compare/image_io.h"
#include "harness/compare/shape.h"
#include "harness/compare/ssim.h"
#include "scene.h"

namespace gc = glgrade::compare;
using Clock = std::chrono::steady_clock;

namespace {

double median_ms(const std::function<void()>& f, int reps) {
  f();  // warm caches and lazily built tables
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) {
    const auto a = Clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - a).count());
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}

void run_quiet(const std::string& cmd) {
  if (std::system((cmd + " >/dev/null 2>&1").c_str()) == -1) std::perror("system");
}

struct Row {
  std::string name;
  double ms;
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

  std::vector<Row> rows;
  auto add = [&](const std::string& n, double ms) { rows.push_back({n, ms}); };
  const double all_typical = median_ms([&] { gc::compare_images(ref, typical, quiet); }, reps);
  add("glgrade all metrics, typical pair (shift+recolour+missing)", all_typical);
  add("glgrade all metrics + evidence images, typical pair",
      median_ms([&] { gc::compare_images(ref, typical, loud); }, reps));
  add("glgrade all metrics, identical pair", median_ms([&] { gc::compare_images(ref, ref, quiet); }, reps));
  add("glgrade all metrics, dense pair (noise on every pixel)",
      median_ms([&] { gc::compare_images(ref, dense, quiet); }, reps));

  const gc::DeviationResult dev = gc::deviation_compare(ref, typical, quiet.threshold, 1, false, {});
  add("  part: shift-tolerant mismatch (typical)",
      median_ms([&] { gc::deviation_compare(ref, typical, quiet.threshold, 1, false, {}); }, reps));
  const cv::Mat fr = gc::foreground_mask(ref, {25, 25, 40}, 24, {});
  const cv::Mat fs = gc::foreground_mask(typical, {25, 25, 40}, 24, {});
  add("  part: offset estimate (typical)", median_ms([&] { gc::estimate_offset(fr, fs, 32); }, reps));
  const double ssim_typical = median_ms([&] { gc::ssim_rgb(ref, typical, dev.changed); }, reps);
  add("  part: SSIM, changed tiles only (typical)", ssim_typical);
  const double ssim_full = median_ms([&] { gc::ssim_rgb(ref, typical); }, reps);
  add("  part: SSIM, whole frame", ssim_full);
  add("  part: FLIP, changed tiles only (typical)",
      median_ms([&] { gc::flip_ldr(ref, typical, 67, dev.changed); }, reps));
  add("  part: FLIP, whole frame", median_ms([&] { gc::flip_ldr(ref, typical, 67); }, reps));

  cv::Mat ref_rgb, typ_rgb;
  cv::cvtColor(ref, ref_rgb, cv::COLOR_RGBA2RGB);
  cv::cvtColor(typical, typ_rgb, cv::COLOR_RGBA2RGB);
  const double qssim = median_ms(
      [&] { cv::quality::QualitySSIM::compute(ref_rgb, typ_rgb, cv::noArray()); }, std::max(5, reps / 3));
  add("cv::quality::QualitySSIM::compute (typical)", qssim);

  const auto dir = std::filesystem::temp_directory_path() / "glgrade-compare-bench";
  std::filesystem::create_directories(dir);
  const std::string a = (dir / "ref.png").string(), b = (dir / "sub.png").string();
  const std::string t = (dir / "tiny.png").string();
  gc::save_png(a, ref);
  gc::save_png(b, typical);
  gc::save_png(t, cv::Mat(1, 1, CV_8UC4, cv::Scalar(0, 0, 0, 255)));
  const std::string magick = "MAGICK_THREAD_LIMIT=1 compare -metric AE ";
  add("ImageMagick compare -metric AE, process, PNG pair",
      median_ms([&] { run_quiet(magick + a + " " + b + " null:"); }, proc_reps));
  add("ImageMagick compare -metric AE, process, 1x1 PNGs (fixed cost)",
      median_ms([&] { run_quiet(magick + t + " " + t + " null:"); }, proc_reps));
  const std::string ours = std::string("OPENCV_FOR_THREADS_NUM=1 ") + GLGRADE_COMPARE_EXE + " ";
  add("glgrade-compare, process, PNG pair",
      median_ms([&] { run_quiet(ours + a + " " + b); }, proc_reps));
  add("glgrade-compare, process, 1x1 PNGs (fixed cost)",
      median_ms([&] { run_quiet(ours + t + " " + t); }, proc_reps));
  std::filesystem::remove_all(dir);

  std::printf("800x600 RGBA8, single thread, medians of %d in-process / %d process runs\n", reps,
              proc_reps);
  std::printf("%-68s %10s %12s\n", "case", "median ms", "x all-typ.");
  for (const Row& r : rows) std::printf("%-68s %10.2f %12.2f\n", r.name.c_str(), r.ms, r.ms / all_typical);
  std::printf("\nQualitySSIM / glgrade SSIM: %.1fx (changed tiles), %.1fx (whole frame)\n",
              qssim / ssim_typical, qssim / ssim_full);
  std::printf("all metrics, typical pair: %.2f ms against a 15 ms goal\n", all_typical);
  return 0;
}
