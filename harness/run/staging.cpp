#include "staging.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "build/compile.h"
#include "build/includes.h"
#include "build/renames.h"
#include "run.h"
#include "sandbox/upload.h"

namespace glgrade::run {
namespace fs = std::filesystem;

namespace {

bool is_text_code(const std::string& name) {
  std::string e = build::extension(name);
  return build::is_source(name) || e == "h" || e == "hpp" || e == "hh" || e == "hxx";
}

std::string read_file(const std::string& path, uint64_t cap) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open: " + std::strerror(errno));
  struct stat st;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(path + ": not a regular file");
  }
  if (static_cast<uint64_t>(st.st_size) > cap) {
    ::close(fd);
    throw InputError(path + ": larger than " + std::to_string(cap >> 20) + " MiB");
  }
  std::string data(static_cast<size_t>(st.st_size), '\0');
  size_t got = 0;
  while (got < data.size()) {
    ssize_t n = ::read(fd, data.data() + got, data.size() - got);
    if (n <= 0) break;
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  data.resize(got);
  return data;
}

}  // namespace

std::string make_work_dir() {
  const char* tmp = std::getenv("TMPDIR");
  std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/glgrade-XXXXXX";
  if (!::mkdtemp(templ.data())) throw std::runtime_error("cannot create a work folder in " + templ);
  ::chmod(templ.c_str(), 0755);
  for (const char* sub : {"src", "build", "home", "tmp"}) {
    std::string p = templ + "/" + sub;
    ::mkdir(p.c_str(), 0777);
    ::chmod(p.c_str(), 0777);  // the step runs as the slot's unprivileged UID
  }
  return templ;
}

Staged::Staged(Staged&& o) noexcept
    : work(std::move(o.work)),
      names(std::move(o.names)),
      sources(std::move(o.sources)),
      main_name(std::move(o.main_name)),
      vrml(o.vrml),
      tcc_unsuitable(std::move(o.tcc_unsuitable)),
      renames(std::move(o.renames)),
      include_fixes(std::move(o.include_fixes)) {
  o.work.clear();
}

Staged::~Staged() {
  if (work.empty() || std::getenv("GLGRADE_KEEP_WORK")) return;
  std::error_code ec;
  fs::remove_all(work, ec);  // does not follow links the program may have planted
}

Staged stage(const std::vector<std::string>& files, const std::string& include_dir,
             const std::string& work) {
  if (files.empty()) throw InputError("no files given");
  sandbox::UploadLimits limits;
  std::vector<sandbox::UploadedFile> uploads;
  for (const std::string& path : files) {
    std::string name = fs::path(path).filename().string();
    std::string why = sandbox::check_upload_name(name, limits);
    if (!why.empty()) throw InputError(path + ": " + why);
    uploads.push_back({name, read_file(path, limits.max_file_bytes)});
  }
  if (std::string why = sandbox::check_uploads(uploads, limits); !why.empty())
    throw InputError(why);

  Staged st;
  st.work = work.empty() ? make_work_dir() : work;
  for (const auto& u : uploads) {
    st.names.push_back(u.name);
    if (build::is_source(u.name)) st.sources.push_back(u.name);
    if (build::extension(u.name) == "wrl" && !st.vrml) {
      st.vrml = true;
      st.main_name = u.name;
    }
  }
  if (!st.vrml) {
    if (st.sources.empty())
      throw InputError("no C or C++ source among the files (.c, .cpp, .cc, .cxx), nor a .wrl");
    st.main_name = st.sources.front();
  }
  // Sources and headers are written as the compiler will see them, include spellings fixed.
  build::IncludeResolver resolver = build::make_resolver(st.names, {include_dir});
  std::set<std::string> defined;
  for (auto& u : uploads) {
    if (!is_text_code(u.name)) continue;
    if (st.tcc_unsuitable.empty()) st.tcc_unsuitable = build::tcc_unsuitable(u.name, u.data);
    defined.merge(build::file_scope_definitions(u.data));
    std::vector<build::IncludeFix> fixes;
    std::string text = build::fix_includes(u.data, resolver, &fixes);
    for (const auto& f : fixes)
      st.include_fixes.push_back(
          {{"file", u.name}, {"line", f.line}, {"written", f.written}, {"used", f.resolved}});
    if (!fixes.empty()) u.data = std::move(text);
  }
  st.renames = build::prefix_collisions(
      defined,
      std::any_of(st.sources.begin(), st.sources.end(), [](auto& s) { return !build::is_cxx(s); }),
      std::any_of(st.sources.begin(), st.sources.end(), build::is_cxx));
  const std::string src = st.work + "/src";
  int dirfd = ::open(src.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  std::string why = dirfd < 0 ? "cannot open " + src : sandbox::write_uploads(dirfd, uploads);
  if (dirfd >= 0) ::close(dirfd);
  if (!why.empty()) throw InputError(why);
  return st;
}

}  // namespace glgrade::run
