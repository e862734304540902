// Reading a whole file: the one way every part of glgrade does it (a script, settings, a
// source, a texture). Always with a size cap, and one kind of error whose message names the
// file and the reason, so that callers only decide whose fault it is.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace glgrade {

struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The bytes of the regular file at `path`, at most `cap` of them. Throws FileError
// ("PATH: cannot open: No such file or directory", "PATH: larger than 1 MiB", "PATH: not a
// regular file"). Files whose size the kernel does not know (/proc) are read up to the cap too.
std::string read_file(const std::string& path, size_t cap);

// "4 MiB", "64 KiB", "100 bytes": a cap as messages say it.
std::string size_words(size_t bytes);

}  // namespace glgrade
