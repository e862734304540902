#include "corpus.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "common/read_file.h"

namespace glgrade::bench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A rubric or a lab program: far below what one submission may be (4 MiB).
std::string read(const fs::path& p) {
  return glgrade::read_file(p.string(), 4u << 20);
}

// The rubric's file name with the program's own extension (a variant may be C++ where the lab
// hands out C): what a student would upload.
std::string handed_in_name(const json& rubric, const fs::path& program) {
  const fs::path wanted = rubric.at("submission").at("files").at(0).get<std::string>();
  return wanted.stem().string() + program.extension().string();
}

// After the last #include, so that the headers' own declaration of auxMainLoop is untouched.
std::string after_includes(const std::string& src, const std::string& line) {
  size_t at = 0;
  for (size_t p = 0; (p = src.find("#include", p)) != std::string::npos; p += 8)
    if (p == 0 || src[p - 1] == '\n') at = src.find('\n', p);
  if (at == std::string::npos) at = src.size();
  return src.substr(0, at) + "\n" + line + "\n" + src.substr(at);
}

std::string broken(const std::string& src, Kind kind) {
  switch (kind) {
    case Kind::compile_error:
      return src + "\nint bench_broken = ;\n";
    case Kind::loops:  // never reaches its main loop, never draws: the sandbox's limits end it
      return after_includes(
          src, "#define auxMainLoop(f) for (volatile int bench_spin = 1; bench_spin;)");
    case Kind::crashes:
      return after_includes(src, "#define auxMainLoop(f) (*(volatile int*)0 = 0)");
    case Kind::as_is:
      break;
  }
  return src;
}

}  // namespace

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::as_is:
      return "as_is";
    case Kind::compile_error:
      return "compile_error";
    case Kind::loops:
      return "loops";
    case Kind::crashes:
      return "crashes";
  }
  return "?";
}

std::vector<Program> load_programs(const std::string& rubrics_dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(rubrics_dir)) {
    const std::string n = e.path().filename().string();
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        n.find(".golden.") == std::string::npos)
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<Program> out;
  for (const fs::path& f : files) {
    const json r = json::parse(read(f), nullptr, true, /*ignore_comments=*/true);
    if (!r.contains("reference") || !r.contains("submission")) continue;
    std::vector<fs::path> programs{f.parent_path() / r.at("reference").get<std::string>()};
    for (const json& v : r.value("variants", json::array()))
      if (v.contains("files") && v["files"].is_string())
        programs.push_back(f.parent_path() / v["files"].get<std::string>());
    for (const fs::path& p : programs)
      out.push_back(
          {r.at("id").get<std::string>(), handed_in_name(r, p), read(p),
           fs::relative(p, fs::path(rubrics_dir).parent_path()).lexically_normal().string(),
           r.value("kind", "") == "vrml"});
  }
  if (out.empty()) throw std::runtime_error("no rubric with a reference under " + rubrics_dir);
  return out;
}

std::vector<Submission> make_burst(const std::vector<Program>& programs, const BurstShape& shape) {
  std::vector<Submission> out;
  if (shape.identical) {
    const auto first = std::find_if(programs.begin(), programs.end(),
                                    [](const Program& p) { return p.assignment == "lab02/app1"; });
    const Program& p = first != programs.end() ? *first : programs.front();
    out.assign(shape.n, Submission{p, Kind::as_is});
    return out;
  }
  if (shape.references) {
    for (const Program& p : programs)
      if (out.empty() || out.back().program.assignment != p.assignment) out.push_back({p});
    return out;
  }
  std::vector<const Program*> breakable;
  for (const Program& p : programs)
    if (!p.scene && p.content.find("auxMainLoop(") != std::string::npos) breakable.push_back(&p);
  std::vector<Kind> kinds(shape.n, Kind::as_is);
  size_t at = 0;
  auto put = [&](double share, Kind k) {
    for (long i = std::lround(share * shape.n); i > 0 && at < kinds.size(); --i) kinds[at++] = k;
  };
  put(shape.compile_errors, Kind::compile_error);
  put(shape.loops, Kind::loops);
  put(shape.crashes, Kind::crashes);
  std::mt19937 rng(shape.seed);
  std::shuffle(kinds.begin(), kinds.end(), rng);
  for (int i = 0; i < shape.n; ++i) {
    const Kind k = kinds[i];
    const Program& p = k == Kind::as_is ? programs[rng() % programs.size()]
                                        : *breakable.at(rng() % breakable.size());
    Submission s{p, k};
    s.program.content = broken(p.content, k);
    s.program.content += p.scene ? "\n# bench submission " + std::to_string(i) + "\n"
                                 : "\n/* bench submission " + std::to_string(i) + " */\n";
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace glgrade::bench
