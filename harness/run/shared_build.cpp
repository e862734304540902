#include "shared_build.h"

#include <fcntl.h>
#include <unistd.h>

#include "sandbox/safe_read.h"
#include "sandbox/sandbox.h"

namespace glgrade::run {
namespace {

constexpr const char* kSo = "student.so";
// A lab program's shared object is ~50-200 KiB; anything near this is not worth keeping.
constexpr size_t kMaxKeptSoBytes = 64u << 20;

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

void keep_build(SharedBuild& shared, const std::string& work, const nlohmann::json& compile) {
  std::string err;
  const Fd dir{sandbox::open_directory_nofollow(work + "/build", &err)};
  if (dir.fd < 0) return;
  std::optional<std::string> bytes =
      sandbox::read_regular_file_nofollow(dir.fd, kSo, kMaxKeptSoBytes, &err);
  if (!bytes || bytes->empty()) return;
  shared.so = std::move(*bytes);
  shared.compile = compile;
}

std::optional<nlohmann::json> place_build(const SharedBuild& shared, const std::string& work) {
  if (shared.so.empty()) return std::nullopt;
  std::string err;
  const Fd dir{sandbox::open_directory_nofollow(work + "/build", &err)};
  if (dir.fd < 0) return std::nullopt;
  const Fd out{::openat(dir.fd, kSo, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644)};
  if (out.fd < 0) return std::nullopt;
  if (!sandbox::write_to_step(out.fd, shared.so)) {
    ::unlinkat(dir.fd, kSo, 0);
    return std::nullopt;
  }
  nlohmann::json c = shared.compile;
  c.erase("step");  // no compile step ran for this scenario
  c["reused"] = true;
  return c;
}

}  // namespace glgrade::run
