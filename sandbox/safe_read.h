// Reading what a sandboxed step left behind without following anything it planted.
//
// The Judge0 escapes (CVE-2024-28185, CVE-2024-28189) were the host following a symlink the
// sandboxed program had put where a result file was expected. These helpers open relative to a
// directory descriptor, refuse symlinks in every component, refuse anything but a regular file
// with a single link, and never read more than the cap (a FIFO cannot block the open either).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace glgrade::sandbox {

// Opens a host directory for use as dirfd (O_DIRECTORY, no symlink as the last component).
// -1 with *error on failure.
int open_directory_nofollow(const std::string& path, std::string* error);

// Reads `relative` (one or more components, no "..", no absolute path, no symlink anywhere)
// under dirfd. nullopt with *error when missing, not a regular file, hard-linked, or over cap.
std::optional<std::string> read_regular_file_nofollow(int dirfd, const std::string& relative,
                                                      size_t cap, std::string* error);

}  // namespace glgrade::sandbox
