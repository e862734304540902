#include "staging.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "build/compile.h"
#include "build/includes.h"
#include "build/renames.h"
#include "common/read_file.h"
#include "run.h"
#include "sandbox/access.h"
#include "sandbox/namespaces.h"
#include "sandbox/upload.h"

namespace glgrade::run {
namespace fs = std::filesystem;

namespace {

bool is_text_code(const std::string& name) {
  std::string e = build::extension(name);
  return build::is_source(name) || e == "h" || e == "hpp" || e == "hh" || e == "hxx";
}

std::string read_upload(const std::string& path, uint64_t cap) {
  try {
    return read_file(path, cap);
  } catch (const FileError& e) {
    throw InputError(e.what());
  }
}

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
}

// src/ build/ home/ tmp/, writable by the slots' UIDs (reachable only through the folder).
bool make_subfolders(const std::string& work) {
  bool ok = true;
  for (const char* sub : {"src", "build", "home", "tmp"}) {
    const std::string p = work + "/" + sub;
    // The step runs as the slot's unprivileged UID.
    if ((::mkdir(p.c_str(), 0777) != 0 && errno != EEXIST) || ::chmod(p.c_str(), 0777) != 0)
      ok = false;
  }
  return ok;
}

}  // namespace

void sweep_work_dirs_of_gone_hosts(const std::string& tmp) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(tmp, ec)) {
    const std::string name = e.path().filename().string();
    long pid = 0;
    char ns[32] = {}, rest[16] = {};
    int end = 0;
    if (std::sscanf(name.c_str(), "glgrade-%ld-%31[0-9]-%15[A-Za-z0-9]%n", &pid, ns, rest, &end) ==
            3 &&
        static_cast<size_t>(end) == name.size() && std::strlen(rest) == 6 &&
        sandbox::host_is_gone(pid, ns) && !e.is_symlink(ec) && e.is_directory(ec))
      fs::remove_all(e.path(), ec);
  }
}

std::string make_work_dir() {
  const char* env_tmp = std::getenv("TMPDIR");
  const std::string tmp = env_tmp && *env_tmp ? env_tmp : "/tmp";
  // A host killed with SIGKILL leaves its folders (its warm runners', a submission being run):
  // the first of a later process of the same pid namespace removes them.
  static std::once_flag swept;
  std::call_once(swept, [&] { sweep_work_dirs_of_gone_hosts(tmp); });
  std::string templ = tmp + "/glgrade-" + std::to_string(::getpid()) + "-" +
                      sandbox::own_pid_namespace() + "-XXXXXX";
  if (!::mkdtemp(templ.data())) throw std::runtime_error("cannot create a work folder in " + templ);
  // mkdtemp's 0700 keeps the host's other users out; each box's UID is let in by an ACL entry
  // (sandbox/access.h). Where TMPDIR's file system keeps no ACLs, the folder is opened to every
  // user as before (said once).
  static const bool closed = [&] {
    if (sandbox::keeps_acls(templ)) return true;
    std::fprintf(stderr,
                 "glgrade: %s keeps no ACLs: work folders are readable by every user of this "
                 "machine while a submission runs\n",
                 tmp.c_str());
    return false;
  }();
  if (!closed) ::chmod(templ.c_str(), 0755);
  make_subfolders(templ);
  return templ;
}

bool empty_work_dir(const std::string& work) {
  // The subfolders stay (emptied): a served box's server, and so each child, works in src/.
  auto empty = [](const std::string& dir, bool keep_subfolders) {
    std::error_code ec;
    bool ok = true;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
      const std::string n = e.path().filename().string();
      std::error_code rm;
      if (keep_subfolders && !e.is_symlink(rm) && e.is_directory(rm) &&
          (n == "src" || n == "build" || n == "home" || n == "tmp"))
        continue;
      fs::remove_all(e.path(), rm);  // does not follow links
      ok = ok && !rm;
    }
    return ok && !ec;
  };
  bool ok = empty(work, true);
  for (const char* sub : {"src", "build", "home", "tmp"}) ok = empty(work + "/" + sub, false) && ok;
  return make_subfolders(work) && ok;
}

Staged::Staged(Staged&& o) noexcept
    : work(std::move(o.work)),
      owns_folder(o.owns_folder),
      names(std::move(o.names)),
      sources(std::move(o.sources)),
      main_name(std::move(o.main_name)),
      vrml(o.vrml),
      tcc_unsuitable(std::move(o.tcc_unsuitable)),
      renames(std::move(o.renames)),
      include_fixes(std::move(o.include_fixes)),
      file_names(std::move(o.file_names)) {
  o.work.clear();
}

const std::string& Staged::student_name(const std::string& staged) const {
  for (const auto& n : file_names)
    if (n.staged == staged) return n.student;
  return staged;
}

std::string Staged::for_student(std::string text) const {
  for (const auto& n : file_names) {
    if (n.staged == n.student) continue;
    std::string out;
    size_t from = 0;
    for (size_t at; (at = text.find(n.staged, from)) != std::string::npos;) {
      const size_t end = at + n.staged.size();
      // "x.c:3:" and "x.c." end the name; "x.cpp" and "ax.c" are other names.
      const bool ends =
          end == text.size() || !is_name_char(text[end]) ||
          (text[end] == '.' && (end + 1 == text.size() || !is_name_char(text[end + 1])));
      const bool whole = (at == 0 || !is_name_char(text[at - 1])) && ends;
      out.append(text, from, at - from);
      out += whole ? n.student : n.staged;
      from = end;
    }
    out.append(text, from, std::string::npos);
    text = std::move(out);
  }
  return text;
}

nlohmann::json Staged::file_names_json() const {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& n : file_names) a.push_back({{"student", n.student}, {"staged", n.staged}});
  return a;
}

Staged::~Staged() {
  if (work.empty() || !owns_folder || std::getenv("GLGRADE_KEEP_WORK")) return;
  std::error_code ec;
  fs::remove_all(work, ec);  // does not follow links the program may have planted
}

Staged stage(const std::vector<std::string>& files, const std::string& include_dir,
             const std::string& work) {
  if (files.empty()) throw InputError("no files given");
  sandbox::UploadLimits limits;
  std::vector<std::string> student;
  for (const std::string& path : files) student.push_back(fs::path(path).filename().string());
  std::vector<sandbox::StagedName> names;
  if (std::string why = sandbox::assign_staged_names(student, limits, &names); !why.empty())
    throw InputError(why);
  std::vector<sandbox::UploadedFile> uploads;
  for (size_t i = 0; i < files.size(); ++i) {
    const sandbox::StagedName& n = names[i];
    uploads.push_back({n.staged, read_upload(files[i], limits.max_file_bytes),
                       n.staged == n.student ? "" : n.student});
  }
  if (std::string why = sandbox::check_uploads(uploads, limits); !why.empty())
    throw InputError(why);

  Staged st;
  st.work = work.empty() ? make_work_dir() : work;
  st.file_names = sandbox::staged_names(uploads);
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
  // A renamed header is included by the student's spelling: the line names its staged name.
  std::map<std::string, std::string> renamed;
  for (const auto& n : st.file_names)
    if (n.staged != n.student) renamed[n.student] = n.staged;
  build::IncludeResolver resolver = build::make_resolver(st.names, {include_dir}, renamed);
  std::set<std::string> defined;
  for (auto& u : uploads) {
    if (!is_text_code(u.name)) continue;
    if (st.tcc_unsuitable.empty())
      st.tcc_unsuitable = st.for_student(build::tcc_unsuitable(u.name, u.data));
    defined.merge(build::file_scope_definitions(u.data));
    std::vector<build::IncludeFix> fixes;
    std::string text = build::fix_includes(u.data, resolver, &fixes);
    for (const auto& f : fixes) {
      const std::string& used = st.student_name(f.resolved);
      if (used == f.written) continue;  // only our renaming: the student's spelling was right
      st.include_fixes.push_back({{"file", st.student_name(u.name)},
                                  {"line", f.line},
                                  {"written", f.written},
                                  {"used", used}});
    }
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
