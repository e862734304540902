#include "catalog.h"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "harness/grade/pipeline.h"
#include "sandbox/upload.h"

namespace glgrade::server {
namespace fs = std::filesystem;

Catalog::Catalog(Store& store, std::string rubrics_dir, std::string data_dir)
    : store_(store), rubrics_dir_(std::move(rubrics_dir)), data_dir_(std::move(data_dir)) {
  for (grade::Rubric& r : grade::load_all(rubrics_dir_)) {
    auto p = std::make_shared<const grade::Rubric>(std::move(r));
    by_version_[p->version] = p;
    builtin_.push_back(p);
  }
}

bool Catalog::is_builtin(const grade::Rubric& r) const {
  for (const RubricPtr& b : builtin_)
    if (b->id == r.id && b->version == r.version) return true;
  return false;
}

void Catalog::install_builtin(const std::string& course) {
  for (const RubricPtr& r : builtin_) {
    const auto a = store_.assignment(course, r->id);
    if (a && a->source == "upload") continue;
    if (!a || a->version != r->version) store_.put_assignment(course, r->id, r->version, "builtin");
  }
}

RubricPtr Catalog::rubric(const Assignment& a) {
  return by_version(a.id, a.version, a.source);
}

RubricPtr Catalog::by_version(const std::string& id, const std::string& version,
                              const std::string& source) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (auto it = by_version_.find(version); it != by_version_.end()) return it->second;
  }
  if (source != "upload")
    throw grade::GraderFault("rubric " + id + " version " + version.substr(0, 12) +
                             " is not in this process's rubrics folder (another checkout?)");
  // Stored as written out: the rubric as NAME.json beside the files it names.
  std::vector<NamedBytes> plain;
  for (NamedBytes& f : store_.rubric_files(version))
    if (f.name.rfind("frames/", 0) != 0) plain.push_back(std::move(f));
  const std::string rubric_name = id.substr(id.find('/') + 1) + ".json";
  if (plain.empty()) throw grade::GraderFault("uploaded rubric " + version + " has no files");
  const std::string dir = data_dir_ + "/rubrics/" + version;
  RubricPtr r;
  try {
    std::error_code ec;
    fs::remove_all(dir, ec);
    r = load_upload(dir, id, plain, rubric_name);
  } catch (const grade::RubricError& e) {
    throw grade::GraderFault(std::string("stored rubric no longer loads: ") + e.what());
  }
  std::lock_guard<std::mutex> lock(mu_);
  return by_version_.emplace(version, r).first->second;
}

namespace {
// An uploaded rubric names only files uploaded with it: a path out of its folder would let it
// grade with (and show in its check's messages) any file of the server.
void only_own_files(const nlohmann::json& j, const std::string& where) {
  static const std::set<std::string> path_keys = {"reference", "files", "script_file", "mask",
                                                  "assets"};
  if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i)
      only_own_files(j[i], where + "[" + std::to_string(i) + "]");
    return;
  }
  if (!j.is_object()) return;
  for (const auto& [k, v] : j.items()) {
    const std::string at = where.empty() ? k : where + "." + k;
    if (path_keys.count(k)) {
      std::vector<nlohmann::json> names = v.is_array()
                                              ? std::vector<nlohmann::json>(v.begin(), v.end())
                                              : std::vector<nlohmann::json>{v};
      for (const nlohmann::json& n : names)
        if (n.is_string()) {
          const std::string s = n.get<std::string>();
          if (s.find('/') != std::string::npos || s.find('\\') != std::string::npos || s.empty() ||
              s[0] == '.')
            throw grade::RubricError(at + ": \"" + s.substr(0, 80) +
                                     "\": an uploaded rubric names the files uploaded with it, by "
                                     "their bare names");
        }
    }
    only_own_files(v, at);
  }
}
}  // namespace

RubricPtr Catalog::load_upload(const std::string& dir, const std::string& id,
                               const std::vector<NamedBytes>& files,
                               const std::string& rubric_name) {
  static const std::regex id_shape(R"(lab[0-9]{2}/[A-Za-z0-9_][A-Za-z0-9._-]{0,63})");
  if (!std::regex_match(id, id_shape))
    throw grade::RubricError("id \"" + id.substr(0, 80) +
                             "\": an assignment id is labNN/NAME (letters, digits, . _ -)");
  const std::string lab = id.substr(0, id.find('/'));
  const std::string name = id.substr(id.find('/') + 1);
  for (const NamedBytes& f : files)
    if (f.name == rubric_name) {
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(f.bytes, nullptr, true, /*ignore_comments=*/true);
      } catch (const nlohmann::json::parse_error& e) {
        throw grade::RubricError(lab + "/" + name + ".json: not valid JSON: " + e.what());
      }
      only_own_files(j, "");
    }
  const std::string folder = dir + "/" + lab;
  fs::create_directories(folder);
  std::vector<sandbox::UploadedFile> out;
  for (const NamedBytes& f : files) {
    const std::string as = f.name == rubric_name ? name + ".json" : f.name;
    if (f.name != rubric_name && as == name + ".json")
      throw grade::RubricError(f.name + ": the same name as the rubric itself");
    out.push_back({as, f.bytes});
  }
  const int dfd = ::open(folder.c_str(), O_DIRECTORY | O_RDONLY | O_CLOEXEC);
  if (dfd < 0) throw grade::GraderFault("cannot open " + folder);
  const std::string err = sandbox::write_uploads(dfd, out);
  ::close(dfd);
  if (!err.empty()) throw grade::RubricError(err);
  return std::make_shared<const grade::Rubric>(
      grade::load_rubric(folder + "/" + name + ".json", lab + "/" + name + ".json"));
}

}  // namespace glgrade::server
