#include "sandbox/mounts.h"

#include <sys/stat.h>

#include "sandbox/shader_cache.h"

namespace glgrade::sandbox {

namespace {
constexpr const char* kThpSettings = "/sys/kernel/mm/transparent_hugepage";
}  // namespace

bool valid_box_path(const std::string& p) {
  if (p.empty() || p[0] != '/') return false;
  if (p.size() > 1 && p.back() == '/') return false;
  size_t i = 1;
  while (i <= p.size()) {
    size_t j = p.find('/', i);
    if (j == std::string::npos) j = p.size();
    std::string part = p.substr(i, j - i);
    if (p.size() > 1 && (part.empty() || part == "." || part == "..")) return false;
    i = j + 1;
  }
  return true;
}

std::string append_mount_args(const Spec& spec, std::vector<std::string>* a) {
  auto add = [&](std::initializer_list<const char*> xs) {
    for (const char* x : xs) a->emplace_back(x);
  };
  add({"--ro-bind", "/usr", "/usr", "--symlink", "usr/lib", "/lib", "--symlink", "usr/lib64",
       "/lib64", "--symlink", "usr/bin", "/bin", "--symlink", "usr/sbin", "/sbin"});
  add({"--ro-bind-try", "/etc/ld.so.cache", "/etc/ld.so.cache"});
  // Read by glibc's malloc for GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (runners): without it malloc
  // takes transparent huge pages for unsupported. Only the THP settings of /sys, read-only.
  add({"--ro-bind-try", kThpSettings, kThpSettings});
  add({"--proc", "/proc", "--dev", "/dev"});
  a->insert(a->end(), {"--size", std::to_string(spec.limits.box_bytes), "--tmpfs", kBoxTmp});
  add({"--dir", kBoxHome});
  for (const Bind& b : spec.binds) {
    if (!valid_box_path(b.box_path)) return "invalid box path for a bind: " + b.box_path;
    if (b.box_path == "/" || b.box_path == "/usr" || b.box_path.rfind("/proc", 0) == 0 ||
        b.box_path.rfind("/dev", 0) == 0) {
      return "a bind may not replace " + b.box_path;
    }
    struct stat st {};
    if (b.host_path.empty() || b.host_path[0] != '/' || ::stat(b.host_path.c_str(), &st) != 0) {
      return "bind source does not exist: " + b.host_path;
    }
    a->insert(a->end(), {b.writable ? "--bind" : "--ro-bind", b.host_path, b.box_path});
  }
  if (std::string err = append_shader_cache_args(spec.shader_cache, a); !err.empty()) return err;
  add({"--remount-ro", "/"});
  return {};
}

}  // namespace glgrade::sandbox
