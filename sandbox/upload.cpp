#include "sandbox/upload.h"

#include <archive.h>
#include <archive_entry.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>

#include "common/file_names.h"

namespace glgrade::sandbox {
namespace {

bool valid_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

std::string check_component(const std::string& part) {
  if (part.empty()) return "empty path component";
  if (part[0] == '.') return "component starts with '.': " + part;
  if (part[0] == '-') return "component starts with '-': " + part;
  for (char c : part) {
    if (!valid_char(c)) return "character not in [A-Za-z0-9._-] in: " + part;
  }
  return {};
}

// A student's name in a message: short, and without the bytes that made it unacceptable.
std::string shown(const std::string& name) {
  std::string s;
  for (unsigned char c : name.substr(0, 80))
    s += c < 0x20 || c == 0x7f ? '?' : static_cast<char>(c);
  return "\"" + s + (name.size() > 80 ? "...\"" : "\"");
}

std::vector<std::string> components(const std::string& path) {
  std::vector<std::string> parts;
  size_t i = 0;
  for (size_t j; (j = path.find('/', i)) != std::string::npos; i = j + 1)
    parts.push_back(path.substr(i, j - i));
  parts.push_back(path.substr(i));
  return parts;
}

// "name_2.c" for the second "name.c".
std::string numbered(const std::string& path, int n) {
  const size_t slash = path.rfind('/');
  const size_t leaf = slash == std::string::npos ? 0 : slash + 1;
  size_t dot = path.rfind('.');
  if (dot == std::string::npos || dot <= leaf) dot = path.size();
  return path.substr(0, dot) + "_" + std::to_string(n) + path.substr(dot);
}

// Fits `path` in `max` bytes by cutting its leaf before the extension; "" if it cannot.
std::string shortened(const std::string& path, size_t max) {
  if (path.size() <= max) return path;
  const size_t slash = path.rfind('/');
  const size_t leaf = slash == std::string::npos ? 0 : slash + 1;
  size_t dot = path.rfind('.');
  if (dot == std::string::npos || dot <= leaf || path.size() - dot > 16) dot = path.size();
  const size_t cut = path.size() - max;
  if (dot - leaf < cut + 4) return "";  // a few characters of the name itself stay
  return path.substr(0, dot - cut) + path.substr(dot);
}

struct ArchiveCloser {
  archive* a;
  ~ArchiveCloser() { archive_read_free(a); }
};

}  // namespace

std::string check_upload_name(const std::string& name, const UploadLimits& limits) {
  if (name.empty()) return "empty name";
  if (name.size() > limits.max_name_bytes)
    return "name longer than " + std::to_string(limits.max_name_bytes) + " bytes";
  if (name[0] == '/') return "absolute path: " + name;
  int depth = 0;
  size_t i = 0;
  while (i <= name.size()) {
    size_t j = name.find('/', i);
    if (j == std::string::npos) j = name.size();
    if (std::string err = check_component(name.substr(i, j - i)); !err.empty()) {
      return err + " (in " + name + ")";
    }
    ++depth;
    i = j + 1;
  }
  if (depth > limits.max_depth)
    return "nested deeper than " + std::to_string(limits.max_depth) + " levels: " + name;
  return {};
}

std::string check_student_name(const std::string& name, const UploadLimits& limits) {
  if (name.empty()) return "a file without a name";
  if (name[0] == '/') return shown(name) + ": an absolute path; send the file alone or in a zip";
  const std::vector<std::string> parts = components(name);
  for (const std::string& part : parts)
    if (std::string why = why_not_a_student_name(part); !why.empty())
      return shown(name) + ": " + (parts.size() > 1 ? shown(part) + " is " : "") + why;
  if (parts.size() > static_cast<size_t>(limits.max_depth))
    return shown(name) + ": nested deeper than " + std::to_string(limits.max_depth) +
           " levels; put the files in fewer folders";
  return {};
}

std::string assign_staged_names(const std::vector<std::string>& student_names,
                                const UploadLimits& limits, std::vector<StagedName>* out) {
  out->assign(student_names.size(), {});
  std::vector<std::string> safe(student_names.size());
  for (size_t i = 0; i < student_names.size(); ++i) {
    const std::string& name = student_names[i];
    if (std::string why = check_student_name(name, limits); !why.empty()) return why;
    std::string path;
    for (const std::string& part : components(name))
      path += (path.empty() ? "" : "/") + safe_file_name(part);
    safe[i] = shortened(path, limits.max_name_bytes);
    if (safe[i].empty())
      return shown(name) + ": its folders' names are longer than " +
             std::to_string(limits.max_name_bytes) + " bytes; rename them shorter";
  }
  // Names that are safe as they are keep them; the others are numbered around them.
  std::set<std::string> used;
  for (size_t i = 0; i < student_names.size(); ++i)
    if (safe[i] == student_names[i] && used.insert(safe[i]).second)
      (*out)[i] = {student_names[i], safe[i]};
  for (size_t i = 0; i < student_names.size(); ++i) {
    if (!(*out)[i].staged.empty()) continue;
    std::string staged = safe[i];
    for (int n = 2; used.count(staged); ++n)
      staged = numbered(shortened(safe[i], limits.max_name_bytes - 8), n);
    used.insert(staged);
    (*out)[i] = {student_names[i], staged};
  }
  return {};
}

std::vector<StagedName> staged_names(const std::vector<UploadedFile>& files) {
  std::vector<StagedName> names;
  for (const UploadedFile& f : files)
    names.push_back({f.student_name.empty() ? f.name : f.student_name, f.name});
  return names;
}

std::string check_uploads(const std::vector<UploadedFile>& files, const UploadLimits& limits) {
  if (files.size() > limits.max_files) {
    return "more than " + std::to_string(limits.max_files) + " files";
  }
  std::set<std::string> names, dirs;
  uint64_t total = 0;
  for (const UploadedFile& f : files) {
    if (std::string err = check_upload_name(f.name, limits); !err.empty()) return err;
    if (!names.insert(f.name).second) return "duplicate name: " + f.name;
    if (f.data.size() > limits.max_file_bytes) {
      return f.name + " is larger than " + std::to_string(limits.max_file_bytes) + " bytes";
    }
    total += f.data.size();
    if (total > limits.max_total_bytes) {
      return "more than " + std::to_string(limits.max_total_bytes) + " bytes in total";
    }
    for (size_t p = f.name.find('/'); p != std::string::npos; p = f.name.find('/', p + 1)) {
      dirs.insert(f.name.substr(0, p));
    }
  }
  for (const std::string& d : dirs) {
    if (names.count(d)) return "name used as both file and folder: " + d;
  }
  return {};
}

bool looks_like_archive(std::string_view d) {
  auto starts = [&](std::string_view magic) { return d.substr(0, magic.size()) == magic; };
  if (starts("PK\x03\x04") || starts("PK\x05\x06")) return true;  // zip, empty zip
  if (starts("\x1f\x8b") || starts("BZh") ||
      starts("\xfd"
             "7zXZ"))
    return true;
  return d.size() >= 262 && d.substr(257, 5) == "ustar";
}

std::string extract_archive(std::string_view data, const UploadLimits& limits,
                            std::vector<UploadedFile>* out) {
  out->clear();
  archive* a = archive_read_new();
  if (!a) return "archive_read_new failed";
  ArchiveCloser closer{a};
  // Only in-process decoders: ARCHIVE_WARN means libarchive would run an external program.
  for (int rc : {archive_read_support_format_zip(a), archive_read_support_format_tar(a),
                 archive_read_support_filter_gzip(a), archive_read_support_filter_bzip2(a),
                 archive_read_support_filter_xz(a)}) {
    if (rc != ARCHIVE_OK) return "this libarchive lacks a built-in zip/tar/gzip/bzip2/xz reader";
  }
  if (archive_read_open_memory(a, data.data(), data.size()) != ARCHIVE_OK) {
    return std::string("not a zip or tar archive: ") + archive_error_string(a);
  }
  uint64_t total = 0;
  archive_entry* e;
  int rc;
  while ((rc = archive_read_next_header(a, &e)) == ARCHIVE_OK) {
    const char* raw = archive_entry_pathname(e);
    std::string name = raw ? raw : "";
    mode_t type = archive_entry_filetype(e);
    if (type == AE_IFDIR) {
      // Folders are implied by the files in them; their names are checked all the same.
      while (!name.empty() && name.back() == '/') name.pop_back();
      if (std::string err = check_student_name(name, limits); !err.empty()) return err;
      continue;
    }
    if (archive_entry_hardlink(e) || archive_entry_symlink(e) || type != AE_IFREG) {
      return "not a regular file: " + shown(name);
    }
    if (std::string err = check_student_name(name, limits); !err.empty()) return err;
    if (out->size() >= limits.max_files) {
      return "more than " + std::to_string(limits.max_files) + " files";
    }
    UploadedFile f{name, {}};
    char buf[65536];
    la_ssize_t n;
    while ((n = archive_read_data(a, buf, sizeof buf)) > 0) {
      total += static_cast<uint64_t>(n);
      if (f.data.size() + n > limits.max_file_bytes) {
        return name + " is larger than " + std::to_string(limits.max_file_bytes) + " bytes";
      }
      if (total > limits.max_total_bytes) {
        return "more than " + std::to_string(limits.max_total_bytes) + " bytes in total";
      }
      f.data.append(buf, static_cast<size_t>(n));
    }
    if (n < 0) return name + ": " + archive_error_string(a);
    out->push_back(std::move(f));
  }
  if (rc != ARCHIVE_EOF) {
    return std::string("damaged archive: ") +
           (archive_error_string(a) ? archive_error_string(a) : "");
  }
  std::vector<std::string> student;
  for (const UploadedFile& f : *out) student.push_back(f.name);
  std::vector<StagedName> names;
  if (std::string err = assign_staged_names(student, limits, &names); !err.empty()) return err;
  for (size_t i = 0; i < out->size(); ++i) {
    UploadedFile& f = (*out)[i];
    if (names[i].staged != f.name) f.student_name = f.name;
    f.name = names[i].staged;
  }
  return check_uploads(*out, limits);
}

namespace {
// Writes `data` as `leaf` in `dir` (which it closes): a new regular file, never through a link.
std::string write_leaf(int dir, const std::string& leaf, const std::string& data,
                       const std::string& shown_as) {
  int fd = ::openat(dir, leaf.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  ::close(dir);
  if (fd < 0) return shown_as + ": " + std::strerror(errno);
  size_t off = 0;
  while (off < data.size()) {
    ssize_t n = ::write(fd, data.data() + off, data.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      return shown_as + ": write failed";
    }
    off += static_cast<size_t>(n);
  }
  ::close(fd);
  return {};
}
}  // namespace

std::string write_uploads(int dirfd, const std::vector<UploadedFile>& files) {
  for (const UploadedFile& f : files) {
    if (std::string err = check_upload_name(f.name); !err.empty()) return err;
  }
  for (const UploadedFile& f : files) {
    // Folders, one component at a time, each opened without following links.
    int dir = ::fcntl(dirfd, F_DUPFD_CLOEXEC, 0);
    size_t start = 0;
    for (size_t p = f.name.find('/'); p != std::string::npos; p = f.name.find('/', start)) {
      std::string part = f.name.substr(start, p - start);
      if (::mkdirat(dir, part.c_str(), 0755) != 0 && errno != EEXIST) {
        ::close(dir);
        return part + ": " + std::strerror(errno);
      }
      int next = ::openat(dir, part.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
      ::close(dir);
      if (next < 0) return part + ": " + std::strerror(errno);
      dir = next;
      start = p + 1;
    }
    if (std::string err = write_leaf(dir, f.name.substr(start), f.data, f.name); !err.empty())
      return err;
  }
  return {};
}

std::string write_student_files(int dirfd, const std::vector<UploadedFile>& files) {
  std::set<std::string> names;
  for (const UploadedFile& f : files) {
    if (f.name.find('/') != std::string::npos) return shown(f.name) + ": a path, not a file name";
    if (std::string err = check_student_name(f.name); !err.empty()) return err;
    if (!names.insert(f.name).second) return "duplicate name: " + shown(f.name);
  }
  for (const UploadedFile& f : files) {
    if (std::string err =
            write_leaf(::fcntl(dirfd, F_DUPFD_CLOEXEC, 0), f.name, f.data, shown(f.name));
        !err.empty())
      return err;
  }
  return {};
}

}  // namespace glgrade::sandbox
