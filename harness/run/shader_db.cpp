#include "shader_db.h"

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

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
  const fs::path made = fs::path(cache_root) / "shaders" / machine_kind();
  fs::create_directories(made, ec);
  if (ec) return fail("cannot create " + made.string() + ": " + ec.message());
  // The folder itself, not a link on the way: the boxes' UIDs must search every real parent.
  const fs::path dir = fs::canonical(made, ec);
  if (ec) return fail("cannot resolve " + made.string() + ": " + ec.message());
  // Mesa, in a writing box, creates its own folders in it as the slot's UID.
  if (::chmod(dir.c_str(), 0777) != 0) return fail("cannot open " + dir.string() + " to the slots");
  for (fs::path p = dir.parent_path(); !p.empty(); p = p.parent_path()) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0 || !(st.st_mode & S_IXOTH))
      return fail(p.string() + " may not be searched by other users, the sandbox's among them");
    if (p == p.root_path()) break;
  }
  return dir.string();
}

}  // namespace glgrade::run
