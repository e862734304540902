// The rubrics the service grades with: the course's built-in ones (the rubrics/ folder every
// process has) and uploaded ones, kept in the database and written out on first use to
// data_dir/rubrics/<version>/ by each process that needs them. Parsed once per version.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "harness/grade/rubric.h"
#include "store.h"

namespace glgrade::server {

using RubricPtr = std::shared_ptr<const grade::Rubric>;

class Catalog {
 public:
  Catalog(Store& store, std::string rubrics_dir, std::string data_dir);

  // Every built-in rubric, loaded at construction (throws grade::RubricError on a bad one).
  const std::vector<RubricPtr>& builtin() const { return builtin_; }
  // One of the installation's own rubrics (the same id and version as a built-in one): its
  // reference is trusted as the installation is (it may write the shader cache).
  bool is_builtin(const grade::Rubric& r) const;
  // Adds every built-in assignment to `course` (or moves it to the rubric's current version),
  // leaving uploaded replacements alone.
  void install_builtin(const std::string& course);

  // The rubric an assignment grades with now; throws grade::GraderFault when this process
  // cannot have it (a built-in rubric of another version than its own folder's).
  RubricPtr rubric(const Assignment& a);
  RubricPtr by_version(const std::string& id, const std::string& version,
                       const std::string& source);

  // Parses uploaded files (a rubric and the files it names, bare names) in a fresh folder:
  // throws grade::RubricError with the loader's message. The folder is `dir` (kept for checks).
  static RubricPtr load_upload(const std::string& dir, const std::string& id,
                               const std::vector<NamedBytes>& files,
                               const std::string& rubric_name);

  std::string data_dir() const { return data_dir_; }

 private:
  Store& store_;
  const std::string rubrics_dir_, data_dir_;
  std::vector<RubricPtr> builtin_;
  std::mutex mu_;
  std::map<std::string, RubricPtr> by_version_;
};

}  // namespace glgrade::server
