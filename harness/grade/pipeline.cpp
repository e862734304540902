#include "pipeline.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <utility>

#include "build/compile.h"
#include "run/results.h"
#include "harness/compare/image_io.h"
#include "harness/grade/references.h"
#include "harness/grade/stopped_start.h"
#include "run/shared_build.h"

namespace glgrade::grade {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string lower_extension(const std::string& path) {
  std::string e = build::extension(path);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

const std::set<std::string> kSources = {"c", "cpp", "cc", "cxx"};
const std::set<std::string> kHeaders = {"h", "hpp", "hh", "hxx"};
const std::set<std::string> kAssets = {"bmp", "rgb", "rgba", "bw", "sgi", "txt", "dat"};
const std::set<std::string> kBinaries = {"exe", "obj", "o", "dll", "so", "lib", "a", "pdb", "ilk",
                                         "pch", "ncb", "res"};

std::string accepted_list(const Rubric& r) {
  if (r.kind == "vrml") return ".wrl";
  return ".c, .cpp (sources), .h (headers), .bmp, .rgb (images)";
}

}  // namespace

void check_submission(const Rubric& r, const std::vector<std::string>& files) {
  if (files.empty())
    throw run::InputError("no files given: hand in the program's source (" + accepted_list(r) + ")");
  if (static_cast<int>(files.size()) > r.max_files)
    throw run::InputError(std::to_string(files.size()) + " files: " + r.id + " takes at most " +
                          std::to_string(r.max_files));
  int sources = 0, scenes = 0;
  for (const std::string& f : files) {
    const std::string name = fs::path(f).filename().string();
    const std::string e = lower_extension(f);
    if (kBinaries.count(e))
      throw run::InputError(name + ": a compiled file; hand in the source (" + accepted_list(r) +
                            "), not what Visual C built from it");
    if (r.kind == "vrml") {
      if (e == "wrl") {
        ++scenes;
        continue;
      }
      if (kSources.count(e) || kHeaders.count(e))
        throw run::InputError(name + ": " + r.id + " is a VRML assignment: hand in one .wrl scene");
      if (!kAssets.count(e))
        throw run::InputError(name + ": not a file of this assignment (accepted: .wrl)");
      continue;
    }
    if (e == "wrl")
      throw run::InputError(name + ": a VRML scene, but " + r.id +
                            " is a C program: hand in the .c or .cpp file");
    if (kSources.count(e)) {
      ++sources;
    } else if (!kHeaders.count(e) && !kAssets.count(e)) {
      throw run::InputError(name + ": not a file of this assignment (accepted: " + accepted_list(r) +
                            ")");
    }
  }
  if (r.kind == "vrml" && scenes != 1)
    throw run::InputError(scenes == 0 ? "no .wrl scene among the files"
                                      : "more than one .wrl scene: hand in one");
  if (r.kind == "glaux" && sources == 0)
    throw run::InputError("no C or C++ source among the files (.c, .cpp): hand in the program");
}

namespace {

// The pixels of capture `name` as an RGBA image, or empty.
cv::Mat kept_frame(const std::vector<run::Frame>* pixels, const std::string& name) {
  if (!pixels) return {};
  for (const run::Frame& f : *pixels) {
    if (f.name != name || f.width <= 0 || f.height <= 0 ||
        f.rgba.size() != static_cast<size_t>(f.width) * f.height * 4)
      continue;
    return cv::Mat(f.height, f.width, CV_8UC4, const_cast<uint8_t*>(f.rgba.data())).clone();
  }
  return {};
}

// The reference's frames as PNG files, by their pixels: a submission's frame that equals one is
// linked from there rather than encoded again (a correct program's frames mostly are).
run::KnownPngs known_pngs(const ScenarioRun& reference) {
  run::KnownPngs out;
  for (const json& c : reference.run.value("captures", json::array())) {
    auto f = reference.frame_files.find(c.value("name", ""));
    if (f == reference.frame_files.end() || !c.contains("sha256")) continue;
    out[run::frame_key(c.value("width", 0), c.value("height", 0), c.value("sha256", ""))] =
        f->second;
  }
  return out;
}

}  // namespace

ScenarioRun load_run(const std::string& dir, json run_json, const std::vector<run::Frame>* pixels) {
  ScenarioRun s;
  for (const json& c : run_json.value("captures", json::array())) {
    const std::string name = c.value("name", ""), file = c.value("file", "");
    if (name.empty() || file.empty()) continue;
    const std::string path = (fs::path(dir) / file).string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) continue;  // the host said why in run.json
    if (cv::Mat kept = kept_frame(pixels, name); !kept.empty()) {
      s.frames[name] = std::move(kept);
      s.frame_files[name] = path;
      continue;
    }
    try {
      s.frames[name] = compare::load_rgba8(path);
    } catch (const std::exception& e) {
      throw GraderFault(std::string("cannot read a frame the run wrote: ") + e.what());
    }
    s.frame_files[name] = path;
  }
  s.run = std::move(run_json);
  return s;
}

sandbox::ShaderCache shader_cache_for(const Environment& env, bool reference) {
  if (env.shader_db.empty()) return {};
  using M = sandbox::ShaderCache::Mode;
  return {reference && env.references_write_shaders ? M::write : M::read, env.shader_db};
}

double scenario_cpu_limit(double reference_cpu, double ceiling) {
  if (!(reference_cpu > 0)) return ceiling;  // not measured: the environment's own
  return std::min(ceiling, std::max(kCpuFloorSeconds, kCpuFactor * reference_cpu));
}

Runs run_scenarios(const Rubric& r, const std::vector<std::string>& files,
                   const std::string& out_dir, const Environment& env, const Runs* reference) {
  Runs runs;
  // The course's assets go with every run; a student's own file of the same name takes the
  // asset's place (staging refuses two files of one name).
  std::set<std::string> given;
  for (const std::string& f : files) given.insert(fs::path(f).filename().string());
  std::vector<std::string> all = files;
  for (const std::string& a : r.assets)
    if (!given.count(fs::path(a).filename().string())) all.push_back(a);
  run::SharedBuild shared_build;  // one gcc build for every scenario (run/shared_build.h)
  std::vector<std::vector<run::Frame>> pixels(r.scenarios.size());  // each run's, until loaded
  std::vector<run::KnownPngs> known(r.scenarios.size());
  std::vector<run::Options> options(r.scenarios.size());
  for (size_t i = 0; i < r.scenarios.size(); ++i) {
    const Scenario& s = r.scenarios[i];
    run::Options& o = options[i];
    o.files = all;
    o.script = s.script;
    o.script_given = true;
    o.out_dir = (fs::path(out_dir) / "runs" / s.id).string();
    o.policy = env.policy;
    o.limits = env.limits;
    if (reference && i < reference->scenarios.size()) {
      const json& ref = reference->scenarios[i].run;
      const double cpu = ref.contains("run") ? ref["run"].value("cpu_seconds", 0.0) : 0.0;
      o.limits.run.cpu_seconds = scenario_cpu_limit(cpu, env.limits.run.cpu_seconds);
      known[i] = known_pngs(reference->scenarios[i]);
      o.known_pngs = &known[i];
    }
    o.pool = env.pool;
    o.install = env.install;
    o.shader_cache = shader_cache_for(env, false);
    // With one scenario nothing would take the build: its bytes are not read back at all.
    if (r.scenarios.size() > 1) o.shared_build = &shared_build;
    o.frames = &pixels[i];
  }
  // The scenario with the most CPU first: a program it stops before its first frame is then
  // not run again in any other that starts alike (stopped_start.h), whatever small differences
  // the references' CPU made between their limits. The runs are independent; only their order
  // changes, and the results stay in the rubric's.
  std::vector<size_t> order(r.scenarios.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return options[a].limits.run.cpu_seconds > options[b].limits.run.cpu_seconds;
  });
  runs.scenarios.resize(r.scenarios.size());
  std::optional<StoppedStart> stopped;
  std::optional<std::pair<std::string, json>> not_compiled;  // the scenario, its run.json
  for (const size_t i : order) {
    const Scenario& s = r.scenarios[i];
    const run::Options& o = options[i];
    json j;
    if (not_compiled) {
      fs::create_directories(o.out_dir);
      j = compiled_like(not_compiled->second, not_compiled->first, s);
    } else if (stopped && starts_alike(*stopped, s, o.limits.run)) {
      fs::create_directories(o.out_dir);
      j = run_like(*stopped, s);
    } else {
      j = env.run_program(o);  // run::InputError passes through: bad input
      if (!stopped) stopped = stopped_before_first_frame(s, o.limits.run, j);
      if (failed_to_compile(j)) not_compiled.emplace(s.id, j);
    }
    {
      std::ofstream out(o.out_dir + "/run.json");
      out << j.dump(1, ' ', false, json::error_handler_t::replace);
    }
    runs.scenarios[i] = load_run(o.out_dir, std::move(j), &pixels[i]);
    pixels[i].clear();
  }
  return runs;
}

GradeOptions grade_options(const Rubric& rubric) {
  GradeOptions opts;
  for (const Criterion& k : rubric.criteria)
    if (const auto* im = std::get_if<ImageSpec>(&k.spec); im && !im->mask_path.empty())
      opts.masks[k.id] = compare::load_rgba8(im->mask_path);
  return opts;
}

Graded grade_submission(const Rubric& r, const std::vector<std::string>& files,
                        const std::string& out_dir, Lang lang, const Environment& env,
                        const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  check_submission(r, files);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw run::InputError("cannot make the output folder " + out_dir + ": " + ec.message());
  Graded g;
  const auto tr = std::chrono::steady_clock::now();
  g.reference = reference_runs(r, env);
  const Runs& reference = g.reference;
  const double ref_ms = ms_since(tr);
  if (progress) progress("running");
  const auto ts = std::chrono::steady_clock::now();
  const Runs submission = run_scenarios(r, files, out_dir, env, &reference);
  const double run_ms = ms_since(ts);
  if (progress) progress("comparing");
  const auto tg = std::chrono::steady_clock::now();
  g.result = grade(r, submission, reference, grade_options(r));
  const double grade_ms = ms_since(tg);
  const auto tw = std::chrono::steady_clock::now();
  g.grade_json = write_grade(out_dir, g.result, r, lang);
  const double write_ms = ms_since(tw);
  g.timing = {{"references_ms", ref_ms}, {"runs_ms", run_ms}, {"grading_ms", grade_ms},
              {"writing_ms", write_ms}, {"total_ms", ms_since(t0)}};
  std::ofstream(out_dir + "/timing.json") << g.timing.dump() << "\n";
  if (progress) progress("graded");
  return g;
}

}  // namespace glgrade::grade
