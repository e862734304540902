#include "win_path.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>

#include "common/file_names.h"
#include "common/read_file.h"
#include "cp1250.h"

namespace glgrade::image {
namespace {

void AppendUtf8(uint32_t cp, std::string* out) {
  if (cp < 0x80) {
    out->push_back(static_cast<char>(cp));
  } else if (cp < 0x800) {
    out->push_back(static_cast<char>(0xC0 | (cp >> 6)));
    out->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {
    out->push_back(static_cast<char>(0xE0 | (cp >> 12)));
    out->push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x110000) {
    out->push_back(static_cast<char>(0xF0 | (cp >> 18)));
    out->push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
    out->push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  }
}

// Decodes UTF-8; returns false on malformed input.
bool DecodeUtf8(const std::string& s, std::vector<uint32_t>* out) {
  out->clear();
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int extra = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : -1;
    if (extra < 0 || (extra > 0 && i + extra >= s.size())) return false;
    uint32_t cp = extra == 0 ? b : b & (0x3F >> extra);
    for (int k = 1; k <= extra; k++) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if ((c & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (c & 0x3F);
    }
    out->push_back(cp);
    i += extra + 1;
  }
  return true;
}

// Simple case folding for the scripts lab file names use: ASCII, Latin-1 and the Latin
// Extended letters of Central European languages (ă ş ţ and ș ț).
uint32_t Fold(uint32_t c) {
  if (c >= 'A' && c <= 'Z') return c + 32;
  if (c >= 0xC0 && c <= 0xDE && c != 0xD7) return c + 32;
  if (c >= 0x100 && c <= 0x17F && c != 0x130 && c != 0x131 && c != 0x138 && c != 0x149) {
    const bool odd_upper = (c >= 0x139 && c <= 0x148) || (c >= 0x179 && c <= 0x17E);
    if (odd_upper ? (c & 1) : !(c & 1)) return c + 1;
    return c;
  }
  if (c >= 0x218 && c <= 0x21B && !(c & 1)) return c + 1;
  return c;
}

// Windows ignores trailing dots and spaces in a name.
std::vector<uint32_t> FoldedName(const std::string& name) {
  std::vector<uint32_t> cps;
  if (!DecodeUtf8(name, &cps)) {
    cps.clear();
    for (unsigned char b : name) cps.push_back(b);
  }
  while (!cps.empty() && (cps.back() == '.' || cps.back() == ' ')) cps.pop_back();
  for (uint32_t& c : cps) c = Fold(c);
  return cps;
}

bool Exists(const std::string& path) {
  struct stat st;
  return lstat(path.c_str(), &st) == 0 || stat(path.c_str(), &st) == 0;
}

// Resolves relative components one by one; `*why` says which one failed.
bool ResolveComponents(const std::string& start, const std::vector<std::string>& parts,
                       std::string* resolved, std::string* why) {
  std::string cur = start;
  for (const std::string& part : parts) {
    const std::string base = cur.empty() ? "." : cur;
    const std::string sep = cur.empty() || cur.back() == '/' ? "" : "/";
    if (part == "..") {
      cur += sep + "..";
      continue;
    }
    if (Exists(cur + sep + part)) {
      cur += sep + part;
      continue;
    }
    DIR* dir = opendir(base.c_str());
    if (!dir) {
      *why = "cannot list folder '" + base + "': " + std::strerror(errno);
      return false;
    }
    const auto want = FoldedName(part);
    // The host stages a student's `textură.bmp` as textura.bmp (common/file_names.h): the
    // spelling the program uses finds it under that name when no name matches as it is.
    const auto want_staged = FoldedName(glgrade::safe_file_name(part));
    std::vector<std::string> matches, staged;
    while (const dirent* e = readdir(dir)) {
      const std::string name = e->d_name;
      if (name == "." || name == "..") continue;
      const auto folded = FoldedName(name);
      if (folded == want) matches.push_back(name);
      if (folded == want_staged) staged.push_back(name);
    }
    closedir(dir);
    if (matches.empty()) matches = staged;
    if (matches.empty() || want.empty()) {
      *why = "no file or folder named '" + part + "' (in any letter case) in '" + base + "'";
      return false;
    }
    // Two names differing only in case cannot both exist on Windows; pick one predictably.
    std::sort(matches.begin(), matches.end());
    cur += sep + matches.front();
  }
  *resolved = cur;
  return true;
}

}  // namespace

std::string AnsiToUtf8(const char* s) {
  std::string in = s ? s : "";
  std::vector<uint32_t> cps;
  if (DecodeUtf8(in, &cps)) return in;
  std::string out;
  for (unsigned char b : in) {
    const uint32_t cp = glgrade_cp1250_to_unicode(b);
    AppendUtf8(cp ? cp : 0xFFFD, &out);
  }
  return out;
}

std::string WideToUtf8(const wchar_t* s) {
  std::string out;
  for (; s && *s; ++s) {
    uint32_t cp = static_cast<uint32_t>(*s);
    // Windows wchar_t strings are UTF-16; a program's literal may carry surrogate pairs.
    if (cp >= 0xD800 && cp < 0xDC00 && s[1] >= 0xDC00 && s[1] < 0xE000) {
      cp = 0x10000 + ((cp - 0xD800) << 10) + (static_cast<uint32_t>(s[1]) - 0xDC00);
      ++s;
    }
    AppendUtf8(cp, &out);
  }
  return out;
}

bool ResolveProgramPath(const std::string& path, std::string* resolved, std::string* why,
                        std::string* note) {
  std::string p = path;
  std::replace(p.begin(), p.end(), '\\', '/');
  if (p.rfind("//?/", 0) == 0) p = p.substr(4);
  bool drive = p.size() >= 2 && p[1] == ':' && std::isalpha(static_cast<unsigned char>(p[0]));
  if (drive) p = p.substr(2);
  const bool absolute = !p.empty() && p[0] == '/';

  std::vector<std::string> parts;
  size_t i = 0;
  while (i <= p.size()) {
    size_t j = p.find('/', i);
    if (j == std::string::npos) j = p.size();
    std::string part = p.substr(i, j - i);
    if (!part.empty() && part != ".") parts.push_back(part);
    i = j + 1;
  }
  if (parts.empty()) {
    *why = "empty file name";
    return false;
  }

  bool ok = ResolveComponents(absolute && !drive ? "/" : "", parts, resolved, why);
  if (!ok && (drive || absolute)) {
    // A path on the author's own machine: the file is most likely in the submission.
    const std::string first_why = *why;
    for (size_t k = 1; k < parts.size() && !ok; k++) {
      std::vector<std::string> tail(parts.begin() + k, parts.end());
      if (tail.front() == "..") continue;
      ok = ResolveComponents("", tail, resolved, why);
    }
    if (!ok) {
      *why = first_why;
      return false;
    }
    *note = "absolute path '" + path + "' not found here; using '" + *resolved + "'";
  }
  if (!ok) return false;
  struct stat st;
  if (stat(resolved->c_str(), &st) != 0) {
    *why = "cannot open '" + *resolved + "': " + std::strerror(errno);
    return false;
  }
  if (!S_ISREG(st.st_mode)) {
    *why = "'" + *resolved + "' is not a regular file";
    return false;
  }
  return true;
}

bool ReadWholeFile(const std::string& path, size_t max_bytes, std::vector<uint8_t>* out,
                   std::string* why) {
  try {
    const std::string data = glgrade::read_file(path, max_bytes);
    out->assign(data.begin(), data.end());
    return true;
  } catch (const glgrade::FileError& e) {
    *why = e.what();
    return false;
  }
}

}  // namespace glgrade::image
