// Frames on disk: PNG and the digest of their pixels.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <system_error>
#include <vector>

namespace glgrade::run {

// Writes 8-bit RGBA rows top-down (as RGB when opaque: compare::save_png); returns an empty
// string or the reason it failed.
std::string write_png(const std::string& path, int width, int height,
                      const std::vector<uint8_t>& rgba);

// SHA-256 of the raw pixels, lower-case hex: equal frames have equal digests whatever the PNG
// encoder did.
std::string sha256_hex(const std::vector<uint8_t>& bytes);

// Frames already on disk as PNG (for a grade, the reference's), by frame_key.
using KnownPngs = std::map<std::string, std::string>;
std::string frame_key(int width, int height, const std::string& sha256);

// `from` put at `to`, where nothing is: a hard link, or a copy across file systems. A copy that
// fails leaves nothing at `to`.
std::error_code link_or_copy(const std::string& from, const std::string& to);

// write_png, unless `known` has a PNG of the same pixels: that file is then linked (or copied)
// into place instead of encoding them again. `path` is replaced, never written through.
std::string keep_png(const std::string& path, int width, int height,
                     const std::vector<uint8_t>& rgba, const std::string& sha256,
                     const KnownPngs* known);

}  // namespace glgrade::run
