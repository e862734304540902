// Uploaded submissions: the names a student may use, and archives unpacked under the same rules.
//
// A name is one or more components (archives may hold a folder) separated by '/', each made of
// [A-Za-z0-9._-] only, not starting with '.' or '-' (so never "..", a hidden file, or something
// the compiler would read as an option), at most max_depth components. Only regular files are
// accepted: links, devices, FIFOs and sockets are refused, which closes zip-slip together with the
// component rules. Everything is validated before anything is written (all or nothing).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace glgrade::sandbox {

struct UploadLimits {
  size_t max_files = 64;
  uint64_t max_file_bytes = 4ull << 20;
  uint64_t max_total_bytes = 16ull << 20;  // uncompressed, so archive bombs stop here
  size_t max_name_bytes = 128;
  int max_depth = 3;
};

struct UploadedFile {
  std::string name;  // validated relative path
  std::string data;
};

// Empty when `name` is acceptable, else why not.
std::string check_upload_name(const std::string& name, const UploadLimits& limits = {});

// Checks a set of plain uploads (names, count, sizes, duplicates). Empty when fine.
std::string check_uploads(const std::vector<UploadedFile>& files, const UploadLimits& limits = {});

// Unpacks a zip or tar (optionally gzip/bzip2/xz compressed) held in memory. Empty on success.
std::string extract_archive(std::string_view archive, const UploadLimits& limits,
                            std::vector<UploadedFile>* out);

// True when the bytes look like an archive this module reads (zip or tar, maybe compressed).
bool looks_like_archive(std::string_view data);

// Writes files under the directory dirfd: directories are created, files opened with
// O_CREAT|O_EXCL|O_NOFOLLOW (an existing entry, link or not, is an error). Empty on success.
std::string write_uploads(int dirfd, const std::vector<UploadedFile>& files);

}  // namespace glgrade::sandbox
