// Frames on disk: PNG and the digest of their pixels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glgrade::run {

// Writes 8-bit RGBA rows top-down (as RGB when opaque: compare::save_png); returns an empty
// string or the reason it failed.
std::string write_png(const std::string& path, int width, int height,
                      const std::vector<uint8_t>& rgba);

// SHA-256 of the raw pixels, lower-case hex: equal frames have equal digests whatever the PNG
// encoder did.
std::string sha256_hex(const std::vector<uint8_t>& bytes);

}  // namespace glgrade::run
