// Windows spellings of #include, made to work on a case-sensitive file system without touching
// anything else in the student's file: `<GL\glaux.h>` becomes `<GL/glaux.h>`, `"GLOS.H"` becomes
// `"glos.h"`, `"Robot.H"` finds the submitted `robot.h`. Every line keeps its number, so
// diagnostics point where the student wrote them.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace glgrade::build {

struct IncludeFix {
  int line = 0;
  std::string written, resolved;
};

// `exists(path)` says whether an include path (with '/' separators, relative to an include
// directory) names a file the compiler will find. `candidates` are all the header paths the
// compiler can find whose case might differ: the submission's files and glgrade's headers.
class IncludeResolver {
 public:
  // `renamed`: submitted files staged under another name, by the name the student wrote.
  IncludeResolver(std::vector<std::string> candidates,
                  std::function<bool(const std::string&)> exists,
                  std::map<std::string, std::string> renamed = {});
  // The spelling to use for `written` (already with '/' separators).
  std::string resolve(const std::string& written) const;

 private:
  std::string spelling(const std::string& written) const;
  std::vector<std::string> candidates_;
  std::function<bool(const std::string&)> exists_;
  std::map<std::string, std::string> renamed_;
};

// Rewrites the #include lines of one source or header file.
std::string fix_includes(const std::string& text, const IncludeResolver& resolver,
                         std::vector<IncludeFix>* fixes = nullptr);

// The resolver for a build: the submission's file names (relative paths, as staged), glgrade's
// include folder, and the system include folders; `renamed` maps the student's names of files
// staged under another name to those names (harness/run/staging.h).
IncludeResolver make_resolver(const std::vector<std::string>& submission_names,
                              const std::vector<std::string>& include_dirs,
                              const std::map<std::string, std::string>& renamed = {});

}  // namespace glgrade::build
