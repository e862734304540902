// Finding the file a Windows program names: backslashes, drive letters, and the case-blind
// matching of each path component that Windows file systems do.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace glgrade::image {

// A program's "ANSI" string as UTF-8: kept as is if it already is valid UTF-8 (sources saved
// as UTF-8), otherwise read as Windows-1250.
std::string AnsiToUtf8(const char* s);
std::string WideToUtf8(const wchar_t* s);

// Resolves `path` (UTF-8, Windows or POSIX spelling) against the current directory. On
// success returns true and the real path of an existing regular file; otherwise false and a
// reason. A drive-letter path (a program written for the author's own disk) falls back to its
// shortest suffix that exists here, noted in `note`.
bool ResolveProgramPath(const std::string& path, std::string* resolved, std::string* why,
                        std::string* note);

// Reads a whole file of at most `max_bytes`.
bool ReadWholeFile(const std::string& path, size_t max_bytes, std::vector<uint8_t>* out,
                   std::string* why);

}  // namespace glgrade::image
