#include "sandbox/shader_cache.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "sandbox/chain.h"

namespace glgrade::sandbox {
namespace fs = std::filesystem;

namespace {

// Written by the writer's boxes or the host alone: owned by one of them, and its group and other
// users may not write it. (lstat: a link is nobody's to follow.)
bool only_writer_wrote(const fs::path& p, mode_t type) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && (st.st_mode & S_IFMT) == type &&
         (st.st_uid == kShaderWriterUid || st.st_uid == ::geteuid()) &&
         (st.st_mode & (S_IWGRP | S_IWOTH)) == 0;
}

// Mesa names its folders after its build (hex); anything else is not its (and a ',' would split
// the list).
bool is_build_id(const std::string& s) {
  return !s.empty() && s.size() <= 64 &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

bool usable(const ShaderCache& c) {
  if (c.mode == ShaderCache::Mode::off || c.host_dir.empty() || c.host_dir[0] != '/') return false;
  struct stat st {};
  return ::stat(c.host_dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

std::vector<std::string> shader_databases(const std::string& host_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  // The folder itself is the host's, its group bits the mask of the writer's ACL entry.
  struct stat top {};
  if (::lstat(host_dir.c_str(), &top) != 0 || !S_ISDIR(top.st_mode) ||
      top.st_uid != ::geteuid() || (top.st_mode & S_IWOTH))
    return out;
  const fs::path sf = fs::path(host_dir) / "mesa_shader_cache_sf";
  if (!only_writer_wrote(sf, S_IFDIR)) return out;
  for (auto it = fs::directory_iterator(sf, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    const std::string id = it->path().filename().string();
    if (!is_build_id(id) || !only_writer_wrote(it->path(), S_IFDIR)) continue;
    const fs::path db = it->path() / "llvmpipe";
    if (only_writer_wrote(db, S_IFDIR) && only_writer_wrote(db / "foz_cache.foz", S_IFREG) &&
        only_writer_wrote(db / "foz_cache_idx.foz", S_IFREG))
      out.push_back("mesa_shader_cache_sf/" + id + "/llvmpipe/foz_cache");
  }
  std::sort(out.begin(), out.end());
  if (out.size() > 7) out.resize(7);  // FOZ_MAX_DBS is 8, one of them Mesa's own
  return out;
}

std::string append_shader_cache_args(const ShaderCache& c, std::vector<std::string>* a) {
  if (c.mode == ShaderCache::Mode::off) return {};
  if (!usable(c)) return "shader cache folder does not exist: " + c.host_dir;
  if (c.mode == ShaderCache::Mode::read && shader_databases(c.host_dir).empty()) return {};
  a->insert(a->end(), {c.mode == ShaderCache::Mode::write ? "--bind" : "--ro-bind", c.host_dir,
                       kBoxShaderCache});
  return {};
}

std::vector<std::string> shader_cache_environment(const ShaderCache& c) {
  const std::vector<std::string> off = {"MESA_SHADER_CACHE_DISABLE=true"};
  if (!usable(c)) return off;
  if (c.mode == ShaderCache::Mode::write)
    // GLGRADE_SHADER_CACHE_WRITE: the runner waits at its end for Mesa's writes (runner/main.cpp).
    return {std::string("MESA_SHADER_CACHE_DIR=") + kBoxShaderCache, "MESA_DISK_CACHE_SINGLE_FILE=1",
            "GLGRADE_SHADER_CACHE_WRITE=1"};
  const std::vector<std::string> dbs = shader_databases(c.host_dir);
  if (dbs.empty()) return off;
  // Mesa opens each listed name relative to its own folder, kBoxShaderScratch +
  // "/mesa_shader_cache_sf/<build id>/llvmpipe": five levels below the root.
  std::string list;
  for (const std::string& db : dbs)
    list += (list.empty() ? "" : ",") + std::string("../../../../..") + kBoxShaderCache + "/" + db;
  return {std::string("MESA_SHADER_CACHE_DIR=") + kBoxShaderScratch, "MESA_DISK_CACHE_SINGLE_FILE=1",
          "MESA_DISK_CACHE_READ_ONLY_FOZ_DBS=" + list};
}

}  // namespace glgrade::sandbox
