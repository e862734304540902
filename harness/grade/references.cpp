#include "references.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>

#include "harness/grade/digest.h"
#include "harness/grade/kept_references.h"

namespace glgrade::grade {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::vector<std::string> runtime_files(const run::Install& in) {
  std::vector<std::string> files;
  for (const char* f : {"glgrade-runner", "libglgrade_runtime.so", "wrap.rsp"})
    files.push_back(in.runtime_dir + "/" + f);
  if (!in.vrml_renderer.empty()) files.push_back(in.vrml_renderer);
  std::error_code ec;
  std::vector<std::string> headers;
  for (auto it = fs::recursive_directory_iterator(in.include_dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file()) headers.push_back(it->path().string());
  std::sort(headers.begin(), headers.end());
  files.insert(files.end(), headers.begin(), headers.end());
  return files;
}

std::string unique_suffix() {
  static std::mt19937_64 rng(std::random_device{}());
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  return std::to_string(::getpid()) + "-" + std::to_string(rng());
}

// Writes `text` to `path` through a temporary file and a rename.
void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-" + unique_suffix();
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw GraderFault("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

std::string read_small(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

constexpr const char* kShadersKept = "shaders-kept";  // the database the run wrote

bool finished_well(const json& j) {
  return j.value("verdict", "") == "ok" && j.value("outcome", "") == "finished";
}

// One scenario of the reference, run into `dir` (which must not exist yet); its run.json.
json run_reference(const Rubric& r, const Scenario& s, const std::string& dir,
                          const Environment& env) {
  run::Options o;
  o.files = r.reference;
  o.files.insert(o.files.end(), r.assets.begin(), r.assets.end());
  o.script = s.script;
  o.script_given = true;
  o.out_dir = dir;
  o.policy = env.policy;
  o.limits = env.limits;
  o.pool = env.pool;  // taken only when its runners' shader cache is this run's (run.h)
  o.install = env.install;
  o.shader_cache = shader_cache_for(env, true);
  json j;
  try {
    j = env.run_program(o);
  } catch (const std::exception& e) {
    throw GraderFault(r.id + ": the reference solution could not be run: " + e.what());
  }
  if (!finished_well(j)) {
    std::string why = j.value("verdict", "?") + ", " + j.value("outcome", "?");
    if (!j.value("verdict_detail", "").empty()) why += " (" + j.value("verdict_detail", "") + ")";
    const std::string diag = j.contains("compile") ? j["compile"].value("diagnostics", "") : "";
    throw GraderFault(r.id + ": the reference solution did not run scenario \"" + s.id +
                      "\" to its end: " + why + (diag.empty() ? "" : "\n" + diag));
  }
  std::ofstream out(dir + "/run.json");
  out << j.dump(1, ' ', false, json::error_handler_t::replace);
  if (!out) throw GraderFault("cannot write " + dir + "/run.json");
  if (o.shader_cache.mode == sandbox::ShaderCache::Mode::write)
    std::ofstream(dir + "/" + kShadersKept) << o.shader_cache.host_dir;
  return j;
}

// A render kept from before the shader database was written (or for another database) is made
// again once, in a writing box, so that the students' runs find the reference's shaders.
bool shaders_kept(const std::string& dir, const Environment& env) {
  const sandbox::ShaderCache c = shader_cache_for(env, true);
  return c.mode != sandbox::ShaderCache::Mode::write ||
         read_small(dir + "/" + kShadersKept) == c.host_dir;
}

}  // namespace

std::string default_cache_dir() {
  if (const char* c = std::getenv("GLGRADE_CACHE"); c && *c) return c;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/glgrade";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/glgrade";
  return "/tmp/glgrade-cache-" + std::to_string(::getuid());
}

std::string runtime_build_id(const run::Install& install, const std::string& cache_dir) {
  const std::vector<std::string> files = runtime_files(install);
  Sha256 stamp;
  for (const std::string& f : files) {
    struct stat st {};
    if (::stat(f.c_str(), &st) != 0) throw GraderFault("glgrade's runtime is incomplete: no " + f);
    stamp.field(f)
        .field(std::to_string(st.st_size))
        .field(std::to_string(st.st_mtim.tv_sec) + "." + std::to_string(st.st_mtim.tv_nsec));
  }
  const std::string memo_dir = cache_dir + "/build-ids";
  const std::string memo = memo_dir + "/" + stamp.hex();
  std::error_code ec;
  if (fs::is_regular_file(memo, ec)) {
    std::string id = read_small(memo);
    if (id.size() == 64) return id;
  }
  Sha256 content;
  for (const std::string& f : files) content.field(fs::path(f).filename().string()).file(f);
  const std::string id = content.hex();
  fs::create_directories(memo_dir, ec);
  if (!ec) write_atomically(memo, id);
  return id;
}

std::string reference_key(const Rubric& r, const Scenario& s, const std::string& build_id) {
  Sha256 h;
  h.field("glgrade-reference-1").field(build_id).field(r.kind);
  for (const std::string& f : r.reference) h.field(fs::path(f).filename().string()).file(f);
  h.field("assets");
  for (const std::string& f : r.assets) h.field(fs::path(f).filename().string()).file(f);
  h.field(script::to_json(s.script).dump());
  return h.hex();
}

Runs reference_runs(const Rubric& r, const Environment& env, bool fresh) {
  const std::string cache = env.cache_dir.empty() ? default_cache_dir() : env.cache_dir;
  std::error_code ec;
  fs::create_directories(cache + "/references", ec);
  if (ec) throw GraderFault("cannot make the cache folder " + cache + ": " + ec.message());
  const std::string build_id = runtime_build_id(env.install, cache);
  Runs runs;
  for (const Scenario& s : r.scenarios) {
    const std::string dir = cache + "/references/" + reference_key(r, s, build_id);
    std::optional<ScenarioRun> kept;
    if (!fresh && fs::is_regular_file(dir + "/run.json", ec)) {
      try {
        kept = kept_references().get(
            dir, [&] { return load_run(dir, json::parse(read_small(dir + "/run.json"))); });
      } catch (const std::exception&) {
        // A damaged entry is made again below.
      }
    }
    if (kept && shaders_kept(dir, env)) {
      runs.scenarios.push_back(std::move(*kept));
      continue;
    }
    const std::string tmp = dir + ".tmp-" + unique_suffix();
    json made = run_reference(r, s, tmp, env);
    if (kept) {
      // Run again only to write the shader database: the entry stays as it was (a grade on
      // another worker may be reading its files), with the marker of what was written.
      write_atomically(dir + "/" + kShadersKept, shader_cache_for(env, true).host_dir);
      fs::remove_all(tmp, ec);
      runs.scenarios.push_back(std::move(*kept));
      continue;
    }
    fs::remove_all(dir, ec);  // fresh, or damaged
    fs::rename(tmp, dir, ec);
    if (ec) {
      fs::remove_all(tmp, ec);  // another grader put the same entry in place first
      runs.scenarios.push_back(load_run(dir, json::parse(read_small(dir + "/run.json"))));
    } else {
      runs.scenarios.push_back(load_run(dir, std::move(made)));
    }
  }
  return runs;
}

}  // namespace glgrade::grade
