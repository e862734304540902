#include "sandbox/upload.h"

#include <archive.h>
#include <archive_entry.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>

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

struct ArchiveCloser {
  archive* a;
  ~ArchiveCloser() { archive_read_free(a); }
};

}  // namespace

std::string check_upload_name(const std::string& name, const UploadLimits& limits) {
  if (name.empty()) return "empty name";
  if (name.size() > limits.max_name_bytes) return "name longer than " +
                                                   std::to_string(limits.max_name_bytes) + " bytes";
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
  if (depth > limits.max_depth) return "nested deeper than " + std::to_string(limits.max_depth) +
                                       " levels: " + name;
  return {};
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
  if (starts("\x1f\x8b") || starts("BZh") || starts("\xfd" "7zXZ")) return true;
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
      if (std::string err = check_upload_name(name, limits); !err.empty()) return err;
      continue;
    }
    if (archive_entry_hardlink(e) || archive_entry_symlink(e) || type != AE_IFREG) {
      return "not a regular file: " + name;
    }
    if (std::string err = check_upload_name(name, limits); !err.empty()) return err;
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
    return std::string("damaged archive: ") + (archive_error_string(a) ? archive_error_string(a) : "");
  }
  return check_uploads(*out, limits);
}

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
    std::string leaf = f.name.substr(start);
    int fd = ::openat(dir, leaf.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    ::close(dir);
    if (fd < 0) return f.name + ": " + std::strerror(errno);
    size_t off = 0;
    while (off < f.data.size()) {
      ssize_t n = ::write(fd, f.data.data() + off, f.data.size() - off);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ::close(fd);
        return f.name + ": write failed";
      }
      off += static_cast<size_t>(n);
    }
    ::close(fd);
  }
  return {};
}

}  // namespace glgrade::sandbox
