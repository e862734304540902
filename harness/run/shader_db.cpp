#include "shader_db.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "sandbox/access.h"
#include "sandbox/chain.h"

namespace glgrade::run {
namespace fs = std::filesystem;

namespace {

// The CPU's model and feature flags: what llvmpipe's generated code depends on.
std::string machine_kind() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model, flags;
  while (std::getline(in, line) && (model.empty() || flags.empty())) {
    if (model.empty() && line.rfind("model name", 0) == 0) model = line;
    if (flags.empty() && line.rfind("flags", 0) == 0) flags = line;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016zx", std::hash<std::string>{}(model + "\n" + flags));
  return hex;
}

}  // namespace

std::string shader_db_folder(const std::string& cache_root, std::string* why) {
  auto fail = [&](const std::string& w) {
    if (why) *why = w;
    return std::string();
  };
  std::error_code ec;
  const fs::path shaders = fs::path(cache_root) / "shaders";
  // Folders of the earlier scheme (<machine>/, open to every user, its files writable by all)
  // are not read any more (sandbox::shader_databases): removed where the host may.
  for (const fs::directory_entry& e : fs::directory_iterator(shaders, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() == 16 && n.find_first_not_of("0123456789abcdef") == std::string::npos)
      fs::remove_all(e.path(), ec);
  }
  // Named after the writer too: the reference renders kept for another folder are made again
  // once, which fills this one (harness/grade/references.cpp).
  const fs::path made =
      shaders / (machine_kind() + "-" + std::to_string(sandbox::kShaderWriterUid));
  fs::create_directories(made, ec);
  if (ec) return fail("cannot create " + made.string() + ": " + ec.message());
  // The folder itself, not a link on the way: the boxes' UIDs must search every real parent.
  const fs::path dir = fs::canonical(made, ec);
  if (ec) return fail("cannot resolve " + made.string() + ": " + ec.message());
  // Readable by every box; writable by the writer's (Mesa creates its folders in it as that UID)
  // and nobody else: by an ACL entry, or, where the file system keeps none, by handing the
  // folder to the writer (root only).
  if (::chmod(dir.c_str(), 0755) != 0) return fail("cannot set the mode of " + dir.string());
  if (std::string err = sandbox::open_to_uid(dir.string(), sandbox::kShaderWriterUid, true);
      !err.empty() && ::chown(dir.c_str(), sandbox::kShaderWriterUid, -1) != 0)
    return fail(err + "; the shader database needs ACLs or root");
  for (fs::path p = dir.parent_path(); !p.empty(); p = p.parent_path()) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0 || !(st.st_mode & S_IXOTH))
      return fail(p.string() + " may not be searched by other users, the sandbox's among them");
    if (p == p.root_path()) break;
  }
  return dir.string();
}

}  // namespace glgrade::run
