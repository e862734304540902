// What both loaders share: bounded little/big-endian reads and the record they return.
#pragma once

#include <GL/glaux.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace glgrade::image {

// Images larger than this on either side are refused: no lab needs them, and a hostile header
// must not make us allocate gigabytes.
constexpr int kMaxImageSide = 8192;
// Enough for an uncompressed 32-bit 8192x8192 bitmap or a worst-case RLE SGI file of that size.
constexpr size_t kMaxImageFileBytes = size_t{300} << 20;

inline uint16_t Le16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | p[1] << 8);
}
inline uint32_t Le32(const uint8_t* p) {
  return p[0] | p[1] << 8 | p[2] << 16 | static_cast<uint32_t>(p[3]) << 24;
}
inline uint16_t Be16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] << 8 | p[1]);
}
inline uint32_t Be32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) << 24 | p[1] << 16 | p[2] << 8 | p[3];
}

// The record the aux API hands out: both it and its pixels come from malloc, because the
// program frees them with free(). Rows are bottom-up, 3 bytes (R, G, B) per texel.
struct RecordDeleter {
  void operator()(AUX_RGBImageRec* r) const {
    if (r) std::free(r->data);
    std::free(r);
  }
};

// A zeroed record of the given size, or nullptr (with `*why`) if memory runs out.
AUX_RGBImageRec* NewRecord(int width, int height, std::string* why);

// Decoders: an image, or nullptr and the reason the file was refused.
AUX_RGBImageRec* DecodeBmp(const std::vector<uint8_t>& file, std::string* why);
AUX_RGBImageRec* DecodeSgi(const std::vector<uint8_t>& file, std::string* why);

// Resolves, reads and decodes a program's image file, logging why when it returns nullptr.
AUX_RGBImageRec* LoadImageFile(const char* api, const std::string& path,
                               AUX_RGBImageRec* (*decode)(const std::vector<uint8_t>&,
                                                          std::string*));

}  // namespace glgrade::image
