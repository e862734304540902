// The submission, copied into a fresh work folder that the steps see as /box: validated names,
// bounded sizes, #include spellings fixed in sources and headers (harness/build/includes.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace glgrade::run {

struct Staged {
  std::string work;                  // host path of the work folder (removed by the destructor)
  std::vector<std::string> names;    // every submitted file, as named in the box
  std::vector<std::string> sources;  // the C/C++ files among them
  std::string main_name;             // the first source, or the scene for VRML
  bool vrml = false;
  std::string tcc_unsuitable;        // build::tcc_unsuitable of the first code file it names
  std::vector<std::string> renames;  // build::prefix_collisions of the code files' definitions
  nlohmann::json include_fixes = nlohmann::json::array();

  Staged() = default;
  Staged(Staged&&) noexcept;
  Staged& operator=(Staged&&) = delete;
  ~Staged();
};

// Throws InputError (run.h) naming the file and the rule it breaks. `work`: an empty folder
// from make_work_dir() to stage into (a pooled runner's), or "" for a new one; the Staged
// owns it either way.
Staged stage(const std::vector<std::string>& files, const std::string& include_dir,
             const std::string& work = "");

// A fresh work folder: src/ build/ home/ tmp/, writable by the slot UIDs.
std::string make_work_dir();

}  // namespace glgrade::run
