#include "sandbox/safe_read.h"

#include <fcntl.h>
#include <linux/openat2.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace glgrade::sandbox {

int open_directory_nofollow(const std::string& path, std::string* error) {
  int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) *error = path + ": " + std::strerror(errno);
  return fd;
}

std::optional<std::string> read_regular_file_nofollow(int dirfd, const std::string& relative,
                                                      size_t cap, std::string* error) {
  if (relative.empty() || relative[0] == '/') {
    *error = "not a relative path: " + relative;
    return std::nullopt;
  }
  open_how how{};
  // O_NONBLOCK: opening a planted FIFO must not block the host.
  how.flags = O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | O_NOCTTY;
  how.resolve = RESOLVE_BENEATH | RESOLVE_NO_SYMLINKS | RESOLVE_NO_MAGICLINKS | RESOLVE_NO_XDEV;
  int fd = static_cast<int>(::syscall(SYS_openat2, dirfd, relative.c_str(), &how, sizeof how));
  if (fd < 0) {
    *error = relative + ": " +
             (errno == ELOOP ? std::string("is or passes through a symbolic link")
              : errno == EXDEV ? std::string("escapes the directory")
                               : std::string(std::strerror(errno)));
    return std::nullopt;
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    *error = relative + ": not a regular file";
    return std::nullopt;
  }
  if (st.st_nlink != 1) {
    *error = relative + ": has " + std::to_string(st.st_nlink) + " links";
    return std::nullopt;
  }
  if (static_cast<uint64_t>(st.st_size) > cap) {
    *error = relative + ": " + std::to_string(st.st_size) + " bytes, over the cap of " +
             std::to_string(cap);
    return std::nullopt;
  }
  ::fcntl(fd, F_SETFL, 0);
  std::string data;
  data.resize(static_cast<size_t>(st.st_size));
  size_t got = 0;
  // Read one byte past the size: a file still growing must not slip past the cap.
  char extra;
  while (got < data.size()) {
    ssize_t n = ::read(fd, data.data() + got, data.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<size_t>(n);
  }
  data.resize(got);
  if (::read(fd, &extra, 1) > 0) {
    *error = relative + ": grew while being read";
    return std::nullopt;
  }
  return data;
}

}  // namespace glgrade::sandbox
