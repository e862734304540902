#include "common/descriptors.h"

#include <dirent.h>

#include <algorithm>
#include <cstdlib>

namespace glgrade {

std::vector<int> open_descriptors(int from) {
  std::vector<int> fds;
  DIR* d = ::opendir("/proc/self/fd");
  if (!d) return fds;
  const int own = ::dirfd(d);
  while (dirent* e = ::readdir(d)) {
    char* end = nullptr;
    const long fd = std::strtol(e->d_name, &end, 10);
    if (end == e->d_name || *end || fd == own || fd < from) continue;
    fds.push_back(static_cast<int>(fd));
  }
  ::closedir(d);
  std::sort(fds.begin(), fds.end());
  return fds;
}

}  // namespace glgrade
