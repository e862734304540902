#include "common/mesa_cache.h"

#include <time.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace glgrade {
namespace {

// The state letter and wait channel of one of our threads, "" if it is gone.
std::string thread_state(const std::string& task) {
  std::ifstream stat(task + "/stat");
  std::string line;
  std::getline(stat, line);
  const size_t paren = line.rfind(')');
  if (paren == std::string::npos || paren + 2 >= line.size()) return "";
  std::ifstream wchan(task + "/wchan");
  std::string w;
  std::getline(wchan, w);
  return std::string(1, line[paren + 2]) + " " + w;
}

}  // namespace

void wait_for_mesa_cache_writes() {
  if (!std::getenv("GLGRADE_SHADER_CACHE_WRITE")) return;
  std::vector<std::string> writers;
  std::error_code ec;
  for (const auto& t : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream comm(t.path() / "comm");
    std::string name;
    std::getline(comm, name);
    if (name.find("disk$") != std::string::npos) writers.push_back(t.path().string());
  }
  int idle_in_a_row = 0;
  for (int i = 0; i < 200 && !writers.empty() && idle_in_a_row < 2; ++i) {
    bool idle = true;
    for (const std::string& w : writers) {
      const std::string st = thread_state(w);
      if (!st.empty() && !(st[0] == 'S' && st.find("futex") != std::string::npos)) idle = false;
    }
    idle_in_a_row = idle ? idle_in_a_row + 1 : 0;
    timespec ts{0, 10 * 1000 * 1000};
    ::nanosleep(&ts, nullptr);
  }
}

}  // namespace glgrade
