// PNG files written byte by byte, so a test controls what encoders would refuse to write: any
// header (a 100000x100000 claim in a hundred bytes), any colour type and depth.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <vector>

namespace glgrade::compare::synth {

using Bytes = std::vector<uint8_t>;

inline void put32(Bytes& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(uint8_t(v >> s));
}

inline void chunk(Bytes& out, const char* type, const Bytes& data) {
  put32(out, uint32_t(data.size()));
  Bytes body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  put32(out, uint32_t(crc32(0, body.data(), uInt(body.size()))));
}

// rows: the raw scanlines without their filter byte (filter 0 is added), in file order (by
// pass when interlaced); no rows give an IDAT with no image data.
struct Png {
  uint32_t width = 1, height = 1;
  uint8_t depth = 8, colour_type = 6, interlace = 0;
  std::vector<Bytes> rows;
  Bytes plte, trns;

  Bytes bytes() const {
    Bytes out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    Bytes ihdr;
    put32(ihdr, width);
    put32(ihdr, height);
    ihdr.insert(ihdr.end(), {depth, colour_type, 0, 0, interlace});
    chunk(out, "IHDR", ihdr);
    if (!plte.empty()) chunk(out, "PLTE", plte);
    if (!trns.empty()) chunk(out, "tRNS", trns);
    Bytes raw;
    for (const Bytes& r : rows) {
      raw.push_back(0);
      raw.insert(raw.end(), r.begin(), r.end());
    }
    uLongf size = compressBound(uLong(raw.size()));
    Bytes z(size);
    compress2(z.data(), &size, raw.data(), uLong(raw.size()), 6);
    z.resize(size);
    chunk(out, "IDAT", z);
    chunk(out, "IEND", {});
    return out;
  }
};

}  // namespace glgrade::compare::synth
