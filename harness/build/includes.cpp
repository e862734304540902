#include "includes.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

namespace glgrade::build {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_space(char c) {
  return c == ' ' || c == '\t';
}

}  // namespace

IncludeResolver::IncludeResolver(std::vector<std::string> candidates,
                                 std::function<bool(const std::string&)> exists,
                                 std::map<std::string, std::string> renamed)
    : candidates_(std::move(candidates)), exists_(std::move(exists)), renamed_(std::move(renamed)) {
  for (const auto& [student, staged] : renamed_) candidates_.push_back(student);
}

std::string IncludeResolver::resolve(const std::string& written) const {
  std::string s = spelling(written);
  auto it = renamed_.find(s);
  return it == renamed_.end() ? s : it->second;
}

std::string IncludeResolver::spelling(const std::string& written) const {
  std::string p = written;
  while (p.rfind("./", 0) == 0) p = p.substr(2);
  if (p.empty() || p[0] == '/') return written;  // absolute: left to the compiler (and sandbox)
  if (exists_(p)) return p;
  const std::string want = lower(p);
  for (const std::string& c : candidates_)
    if (lower(c) == want) return c;
  // System headers written in capitals (<Math.h>, <STDIO.H>).
  if (exists_(want)) return want;
  return p;
}

std::string fix_includes(const std::string& text, const IncludeResolver& resolver,
                         std::vector<IncludeFix>* fixes) {
  std::string out;
  out.reserve(text.size());
  size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string ln = text.substr(pos, end - pos);
    ++line;
    // # [spaces] include [spaces] <...> or "..."
    size_t i = 0;
    while (i < ln.size() && is_space(ln[i])) ++i;
    if (i < ln.size() && ln[i] == '#') {
      size_t j = i + 1;
      while (j < ln.size() && is_space(ln[j])) ++j;
      if (ln.compare(j, 7, "include") == 0) {
        size_t k = j + 7;
        while (k < ln.size() && is_space(ln[k])) ++k;
        if (k < ln.size() && (ln[k] == '<' || ln[k] == '"')) {
          char close = ln[k] == '<' ? '>' : '"';
          size_t e = ln.find(close, k + 1);
          if (e != std::string::npos) {
            std::string written = ln.substr(k + 1, e - k - 1);
            std::string slashed = written;
            std::replace(slashed.begin(), slashed.end(), '\\', '/');
            std::string resolved = resolver.resolve(slashed);
            if (resolved != written) {
              if (fixes) fixes->push_back({line, written, resolved});
              ln = ln.substr(0, k + 1) + resolved + ln.substr(e);
            }
          }
        }
      }
    }
    out += ln;
    if (end < text.size()) out += '\n';
    pos = end + 1;
  }
  return out;
}

IncludeResolver make_resolver(const std::vector<std::string>& submission_names,
                              const std::vector<std::string>& include_dirs,
                              const std::map<std::string, std::string>& renamed) {
  namespace fs = std::filesystem;
  std::vector<std::string> candidates = submission_names;
  for (const std::string& root : include_dirs) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(root, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it.depth() > 3) it.disable_recursion_pending();
      if (it->is_regular_file(ec))
        candidates.push_back(fs::relative(it->path(), root, ec).string());
    }
  }
  const std::vector<std::string> system = {"/usr/include", "/usr/include/x86_64-linux-gnu",
                                           "/usr/lib/gcc/x86_64-linux-gnu/12/include"};
  std::vector<std::string> roots = include_dirs;
  roots.insert(roots.end(), system.begin(), system.end());
  std::set<std::string> names(submission_names.begin(), submission_names.end());
  auto exists = [roots, names](const std::string& rel) {
    if (names.count(rel)) return true;
    struct stat st;
    for (const std::string& r : roots)
      if (::stat((r + "/" + rel).c_str(), &st) == 0 && S_ISREG(st.st_mode)) return true;
    return false;
  };
  // System folders are too large to list; their GL/ folders are what lab programs spell in
  // other cases (<gl/glu.h>).
  for (const std::string& root : system) {
    std::error_code ec;
    for (const auto& f : fs::directory_iterator(root + "/GL", ec))
      if (f.is_regular_file(ec)) candidates.push_back("GL/" + f.path().filename().string());
  }
  return IncludeResolver(std::move(candidates), exists, renamed);
}

}  // namespace glgrade::build
