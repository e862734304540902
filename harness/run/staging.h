// The submission, copied into a fresh work folder that the steps see as /box: validated names,
// bounded sizes, #include spellings fixed in sources and headers (harness/build/includes.h).
//
// Files are staged under safe names (sandbox/upload.h): `lab 2 pătrat.c` is compiled as
// lab_2_patrat.c. Everything a student reads names their own file: Staged::file_names pairs
// the two, student_name() and for_student() turn staged names back (diagnostics of tcc and
// gcc, run.json's program, files and include_fixes), and later stages (the grader, the
// service) take the pairs from run.json's `file_names` (docs/run-json.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sandbox/upload.h"

namespace glgrade::run {

struct Staged {
  std::string work;                  // host path of the work folder (removed by the destructor)
  bool owns_folder = true;           // false: a served box's, left to its owner to empty
  std::vector<std::string> names;    // every submitted file, as named in the box
  std::vector<std::string> sources;  // the C/C++ files among them
  std::string main_name;             // the first source, or the scene for VRML
  bool vrml = false;
  std::string tcc_unsuitable;        // build::tcc_unsuitable of the first code file it names
  std::vector<std::string> renames;  // build::prefix_collisions of the code files' definitions
  nlohmann::json include_fixes = nlohmann::json::array();
  std::vector<sandbox::StagedName> file_names;  // every file: the student's name, the staged one

  // The student's name of a staged name (itself when it was not renamed).
  const std::string& student_name(const std::string& staged) const;
  // `text` (compiler diagnostics, messages) with every staged name that differs from the
  // student's replaced by the student's name, where it stands as a whole name.
  std::string for_student(std::string text) const;
  // file_names as run.json has them: [{"student": ..., "staged": ...}].
  nlohmann::json file_names_json() const;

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

// A fresh work folder, TMPDIR/glgrade-<pid>-<pid namespace>-XXXXXX with src/ build/ home/ tmp/
// writable by the slot UIDs, the folder itself closed to every other user (sandbox/access.h). The first call of a process removes those of hosts of its pid
// namespace that are gone (killed before they could).
std::string make_work_dir();
// The removal itself, in the folder `tmp`.
void sweep_work_dirs_of_gone_hosts(const std::string& tmp);

// Everything a run put in a work folder removed, its src/ build/ home/ tmp/ made again empty:
// a served box's folder between two runs. False when something could not be removed.
bool empty_work_dir(const std::string& work);

}  // namespace glgrade::run
