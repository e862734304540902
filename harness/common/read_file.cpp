#include "common/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

namespace glgrade {
namespace {

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string size_words(size_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::string read_file(const std::string& path, size_t cap) {
  // O_NONBLOCK: a FIFO in the path's place must not hang the reader (it is refused below).
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (f.fd < 0) throw FileError(path + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) throw FileError(path + ": cannot stat: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw FileError(path + ": is a folder, not a file");
  if (!S_ISREG(st.st_mode)) throw FileError(path + ": not a regular file");
  const std::string too_large = path + ": larger than " + size_words(cap);
  if (static_cast<uint64_t>(st.st_size) > cap) throw FileError(too_large);
  std::string data;
  data.resize(st.st_size > 0 ? static_cast<size_t>(st.st_size) : 4096);
  size_t got = 0;
  for (;;) {
    if (got == data.size()) {
      if (got > cap) throw FileError(too_large);
      data.resize(std::min(data.size() * 2, cap + 1));
    }
    ssize_t n = ::read(f.fd, data.data() + got, data.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw FileError(path + ": cannot read: " + std::strerror(errno));
    if (n == 0) break;
    got += static_cast<size_t>(n);
  }
  if (got > cap) throw FileError(too_large);  // it grew while being read
  data.resize(got);
  return data;
}

}  // namespace glgrade
