// Uploaded submissions: the names a student may use, the safe names their files are staged
// under, and archives unpacked under the same rules.
//
// A student's name (a plain upload, or an archive entry: components separated by '/') is taken
// as they wrote it on Windows, spaces, diacritics and upper-case extensions included; only what
// is dangerous is refused (common/file_names.h: "..", a hidden file, '\', NUL, control
// characters, invalid UTF-8, components over 255 bytes), with a message that says what to
// rename. Each file is then staged under a safe name (assign_staged_names): one or more
// components of [A-Za-z0-9._-] only, not starting with '.' or '-' (so never "..", a hidden
// file, or something the compiler would read as an option), at most max_depth components
// (check_upload_name). Only safe names are ever written. The pairs (student name, staged name)
// go with the files, so that every later stage shows the student their own name.
//
// Only regular files are accepted: links, devices, FIFOs and sockets are refused, which closes
// zip-slip together with the component rules. Everything is validated before anything is
// written (all or nothing).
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
  std::string name;  // the staged name: a validated relative path (check_upload_name)
  std::string data;
  std::string student_name = {};  // as the student named it; empty when it is `name`
};

// A file as the student named it and as it is staged (written, compiled, run).
struct StagedName {
  std::string student, staged;
};

// Empty when `name` is acceptable as a staged name, else why not.
std::string check_upload_name(const std::string& name, const UploadLimits& limits = {});

// Empty when `name` is acceptable as a student's name (a relative path of at most max_depth
// components, each as common/file_names.h allows), else why not, saying what to rename.
std::string check_student_name(const std::string& name, const UploadLimits& limits = {});

// Staged names for the student's names, in order: each component made safe (safe_file_name),
// a name that is safe already kept as it is, a collision ("a b.c" beside "a_b.c") given a
// number ("a_b_2.c"), a name over max_name_bytes shortened before its extension. Empty on
// success, else why (check_student_name's reasons, naming the file).
std::string assign_staged_names(const std::vector<std::string>& student_names,
                                const UploadLimits& limits, std::vector<StagedName>* out);

// The student's name of each file of `files`, paired with its staged name.
std::vector<StagedName> staged_names(const std::vector<UploadedFile>& files);

// Checks a set of plain uploads (names, count, sizes, duplicates). Empty when fine.
std::string check_uploads(const std::vector<UploadedFile>& files, const UploadLimits& limits = {});

// Unpacks a zip or tar (optionally gzip/bzip2/xz compressed) held in memory. Empty on success.
// Entries are named as the student named them (check_student_name) and staged under
// assign_staged_names's names.
std::string extract_archive(std::string_view archive, const UploadLimits& limits,
                            std::vector<UploadedFile>* out);

// True when the bytes look like an archive this module reads (zip or tar, maybe compressed).
bool looks_like_archive(std::string_view data);

// Writes files under the directory dirfd: directories are created, files opened with
// O_CREAT|O_EXCL|O_NOFOLLOW (an existing entry, link or not, is an error). Empty on success.
std::string write_uploads(int dirfd, const std::vector<UploadedFile>& files);

// Writes plain files (no folders) under the names the students gave them (check_student_name),
// for a program that stages them itself (the grader's runner does, and shows the student their
// own names): each a new regular file, never through a link. Empty on success.
std::string write_student_files(int dirfd, const std::vector<UploadedFile>& files);

}  // namespace glgrade::sandbox
