// Names a submission defines that the force-included prefix header also declares.
//
// Visual C declared few C library names in a lab program that includes only windows.h and the
// GL headers; glgrade_prefix.h includes the C headers (so that strlen, malloc, printf keep
// working without their #include, as they did in C), and glibc declares many more names there
// than the Microsoft CRT did: `static int time = 0;`, a global `y1`, `index`, `random`,
// `remove` or `exp` would be "redeclared as different kind of symbol". Such a name the
// submission defines at file scope (a variable, a function with a body, a typedef, an
// enumerator) is renamed in the student's code only, `#define time glgrade_student_time` after
// the prefix, for every file of the submission alike; the prefix keeps the library's `time`, and
// the precompiled header stays valid. A name the submission only declares (`double exp(double);`)
// is the library's and keeps its name.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace glgrade::build {

// The names `text` (C or C++ source) defines at file scope: outside function bodies, struct and
// class bodies and named namespaces; inside `extern "C" {}` and unnamed namespaces. Comments,
// literals and preprocessor lines are skipped. Pure: it never fails, whatever the text.
std::set<std::string> file_scope_definitions(const std::string& text);

// Of `defined` (the union over a submission's code files), the names the prefix declares in C
// (any C source) or C++ (any C++ source), sorted.
std::vector<std::string> prefix_collisions(const std::set<std::string>& defined, bool c, bool cxx);

inline constexpr const char* kRenamesHeader = "glgrade_renames.h";
inline constexpr const char* kRenamedPrefix = "glgrade_student_";

// The lines that rename them, included after the prefix header (inline: the runner's tcc uses
// it too, without linking the build stage).
inline std::string renames_header(const std::vector<std::string>& names) {
  std::string h = "/* glgrade: this submission's own names that the C library declares too */\n";
  for (const std::string& n : names)
    h += "#undef " + n + "\n#define " + n + " " + kRenamedPrefix + n + "\n";
  return h;
}

// Diagnostics as the student should read them: renamed names (and main) under their own name,
// no line of the renames header, and the grader's folders (as the compiler saw them) as
// "<glgrade>": "In file included from <glgrade>/glgrade_prefix.h:6".
std::string tidy_diagnostics(std::string text, const std::vector<std::string>& grader_dirs);

}  // namespace glgrade::build
