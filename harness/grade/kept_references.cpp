#include "harness/grade/kept_references.h"

#include <sys/stat.h>

#include <iterator>

namespace glgrade::grade {
namespace {

// Which run.json this is: "" when there is none (nothing is kept then).
std::string identity_of(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";
  return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino) + ":" +
         std::to_string(st.st_size) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
}

size_t pixel_bytes(const ScenarioRun& r) {
  size_t n = 0;
  for (const auto& [name, image] : r.frames) n += image.total() * image.elemSize();
  return n;
}

}  // namespace

ScenarioRun KeptReferences::get(const std::string& dir, const std::function<ScenarioRun()>& load) {
  // Taken before reading: an entry replaced while it is read is then known by the old file's
  // identity, and read again at its next use.
  const std::string identity = identity_of(dir + "/run.json");
  {
    std::lock_guard<std::mutex> lock(m_);
    auto it = by_dir_.find(dir);
    if (it != by_dir_.end()) {
      if (it->second->identity == identity) {
        lru_.splice(lru_.begin(), lru_, it->second);
        return it->second->run;  // the frames' pixels are shared, never written
      }
      drop(it->second);
    }
  }
  ScenarioRun run = load();
  if (!identity.empty()) keep({dir, identity, run, pixel_bytes(run)});
  return run;
}

void KeptReferences::keep(Entry e) {
  if (e.bytes > budget_) return;
  std::lock_guard<std::mutex> lock(m_);
  if (auto it = by_dir_.find(e.dir); it != by_dir_.end()) drop(it->second);  // read meanwhile
  while (!lru_.empty() && bytes_ + e.bytes > budget_) drop(std::prev(lru_.end()));
  bytes_ += e.bytes;
  lru_.push_front(std::move(e));
  by_dir_[lru_.front().dir] = lru_.begin();
}

void KeptReferences::drop(std::list<Entry>::iterator e) {
  bytes_ -= e->bytes;
  by_dir_.erase(e->dir);
  lru_.erase(e);
}

size_t KeptReferences::bytes() const {
  std::lock_guard<std::mutex> lock(m_);
  return bytes_;
}

size_t KeptReferences::entries() const {
  std::lock_guard<std::mutex> lock(m_);
  return lru_.size();
}

KeptReferences& kept_references() {
  static KeptReferences kept(32u << 20);
  return kept;
}

}  // namespace glgrade::grade
