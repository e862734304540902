// Reference cache entries kept in memory between grades, as they were read from disk: without
// it every grade decodes each of its reference frames' PNGs again (~1 ms a frame, 3 frames a
// grade; 7% of a busy server's own CPU). An entry is known by its run.json (inode, size,
// modification time): an entry made again in its place is read again. The least recently used
// go first beyond a budget of pixel bytes.
#pragma once

#include <cstddef>
#include <functional>
#include <list>
#include <map>
#include <mutex>
#include <string>

#include "harness/grade/grade.h"

namespace glgrade::grade {

class KeptReferences {
 public:
  explicit KeptReferences(size_t budget_bytes) : budget_(budget_bytes) {}

  // The entry in `dir` as `load` reads it, from memory when dir/run.json is the file read
  // before. What `load` throws goes to the caller, and nothing is kept.
  ScenarioRun get(const std::string& dir, const std::function<ScenarioRun()>& load);

  size_t bytes() const;
  size_t entries() const;

 private:
  struct Entry {
    std::string dir, identity;
    ScenarioRun run;
    size_t bytes = 0;
  };
  void keep(Entry e);
  void drop(std::list<Entry>::iterator e);  // with m_ held

  const size_t budget_;
  mutable std::mutex m_;
  std::list<Entry> lru_;  // most recently used first
  std::map<std::string, std::list<Entry>::iterator> by_dir_;
  size_t bytes_ = 0;
};

// The process's own: 32 MiB of pixels, a deadline's lab or two (the references of all 44
// assignments take 67 MiB).
KeptReferences& kept_references();

}  // namespace glgrade::grade
