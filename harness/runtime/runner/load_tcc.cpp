#include <dlfcn.h>
#include <libtcc.h>
#include <unistd.h>

#include <sstream>

#include "build/renames.h"
#include "common/read_file.h"
#include "load.h"

namespace glgrade::runner {
namespace {

constexpr size_t kDiagnosticsCap = 64 << 10;
constexpr size_t kFileCap = 16 << 20;  // above the host's own caps on uploads and the wrap list

struct Diagnostics {
  std::string text;
  bool quiet = false;  // while the wrapped symbols are added: "defined twice" is expected there
};

void on_error(void* opaque, const char* message) {
  auto* d = static_cast<Diagnostics*>(opaque);
  if (d->quiet || d->text.size() >= kDiagnosticsCap) return;
  d->text += message;
  d->text += '\n';
}

// Visual C linked what `#pragma comment(lib, "opengl32.lib")` named; tcc would look the
// library up and fail. The line is blanked, so the numbering of the rest stays.
std::string without_pragma_comment_lib(std::string text) {
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    size_t i = text.find_first_not_of(" \t", pos);
    if (i < end && text[i] == '#') {
      size_t j = text.find_first_not_of(" \t", i + 1);
      if (j < end && text.compare(j, 6, "pragma") == 0) {
        size_t k = text.find_first_not_of(" \t", j + 6);
        if (k < end && text.compare(k, 7, "comment") == 0)
          for (size_t c = pos; c < end; ++c)
            if (text[c] != '\r') text[c] = ' ';
      }
    }
    pos = end + 1;
  }
  return text;
}

// "--wrap=NAME" per line.
std::vector<std::string> wrapped_names(const std::string& path) {
  std::vector<std::string> names;
  std::istringstream in(glgrade::read_file(path, kFileCap));
  for (std::string line; std::getline(in, line);)
    if (line.rfind("--wrap=", 0) == 0) names.push_back(line.substr(7));
  return names;
}

// What comes first in every unit, as gcc's -include does.
std::string include_prefix(const std::string& prefix) {
  return prefix.empty() ? "#include <glgrade_prefix.h>\n" : "#include \"" + prefix + "\"\n";
}

}  // namespace

std::string tcc_prefix_of(const char* runner_path) {
  std::string dir = runner_path ? runner_path : "";
  const size_t slash = dir.rfind('/');
  dir = slash == std::string::npos ? "." : dir.substr(0, slash);
  const std::string path = dir + "/tcc/glgrade_prefix.h";
  // Quoted in an #include: a folder name that would end the string is not taken.
  if (path.find_first_of("\"\\\n") != std::string::npos || ::access(path.c_str(), R_OK) != 0)
    return "";
  return path;
}

void warm_up_tcc(const std::vector<std::string>& include_dirs, const std::string& prefix) {
  TCCState* s = tcc_new();
  tcc_set_error_func(s, nullptr, [](void*, const char*) {});
  tcc_set_output_type(s, TCC_OUTPUT_MEMORY);
  tcc_set_options(s, "-w");
  for (const std::string& d : include_dirs) tcc_add_include_path(s, d.c_str());
  tcc_compile_string(s, include_prefix(prefix).c_str());
  tcc_delete(s);
}

Loaded compile_with_tcc(const TccRequest& r) {
  Loaded l;
  std::vector<std::string> wrapped;
  try {
    wrapped = wrapped_names(r.wrap_list);
  } catch (const glgrade::FileError& e) {
    l.error = std::string("glgrade: cannot read the wrap list: ") + e.what();
    return l;
  }
  if (wrapped.empty()) {
    l.error = "glgrade: the wrap list " + r.wrap_list + " is empty";
    return l;
  }
  // Never deleted: the program's code and data live in the state's memory.
  TCCState* s = tcc_new();
  static Diagnostics diag;
  tcc_set_error_func(s, &diag, on_error);
  tcc_set_output_type(s, TCC_OUTPUT_MEMORY);
  // The same language as the gcc build: no warnings, the prefix header's declarations, main
  // renamed (see harness/build/CMakeLists.txt).
  tcc_set_options(s, "-w");
  for (const std::string& d : r.include_dirs) tcc_add_include_path(s, d.c_str());
  tcc_add_include_path(s, ".");
  tcc_define_symbol(s, "main", "glgrade_user_main");
  const std::string renames = glgrade::build::renames_header(r.renames);
  for (const std::string& src : r.sources) {
    std::string text;
    try {
      text = glgrade::read_file(src, kFileCap);
    } catch (const glgrade::FileError& e) {
      l.error = e.what();
      return l;
    }
    // The prefix is included first, as gcc's -include does; #line keeps the student's names
    // and numbers in diagnostics.
    std::string unit = include_prefix(r.prefix) + renames + "#line 1 \"" + src + "\"\n" +
                       without_pragma_comment_lib(std::move(text));
    if (tcc_compile_string(s, unit.c_str()) < 0) {
      l.error = diag.text;
      return l;
    }
  }
  diag.quiet = true;
  for (const std::string& name : wrapped)
    if (void* w = dlsym(RTLD_DEFAULT, ("__wrap_" + name).c_str()))
      tcc_add_symbol(s, name.c_str(), w);
  diag.quiet = false;
  if (tcc_relocate(s, TCC_RELOCATE_AUTO) < 0) {
    l.error = diag.text;
    return l;
  }
  l.ok = true;
  l.program.main = reinterpret_cast<MainFn>(tcc_get_symbol(s, "glgrade_user_main"));
  l.program.win_main = reinterpret_cast<WinMainFn>(tcc_get_symbol(s, "WinMain"));
  return l;
}

}  // namespace glgrade::runner
