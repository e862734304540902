// Windows .bmp files as auxDIBImageLoad reads them (through GDI in the original): core, info,
// V4 and V5 headers; 1/4/8-bit palettized (also RLE4/RLE8), 16/24/32-bit (also bitfields);
// bottom-up and top-down. Every offset is checked against the file size.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

#include "image_rec.h"

namespace glgrade::image {
namespace {

enum Compression : uint32_t { kRgb = 0, kRle8 = 1, kRle4 = 2, kBitfields = 3, kAlphaBitfields = 6 };

struct Channel {
  uint32_t mask = 0;
  int shift = 0;
  uint64_t max = 0;  // the mask's value range after shifting
};

bool MakeChannel(uint32_t mask, Channel* c) {
  c->mask = mask;
  if (mask == 0) return true;
  c->shift = __builtin_ctz(mask);
  const uint64_t field = mask >> c->shift;
  if ((field & (field + 1)) != 0) return false;  // not one contiguous run of bits
  c->max = field;
  return true;
}

uint8_t Extract(const Channel& c, uint32_t px) {
  if (c.mask == 0) return 0;
  const uint64_t v = (px & c.mask) >> c.shift;
  return static_cast<uint8_t>((v * 255 + c.max / 2) / c.max);
}

struct Header {
  int64_t width = 0, height = 0;
  bool top_down = false;
  int bpp = 0;
  uint32_t compression = kRgb;
  uint32_t colours_used = 0;
  uint32_t header_size = 0;
  size_t masks_end = 0;  // end of the header and of any masks that follow it
  uint32_t masks[3] = {0, 0, 0};
  bool has_masks = false;
  int palette_entry = 4;
};

bool ParseHeader(const std::vector<uint8_t>& f, Header* h, std::string* why) {
  if (f.size() < 14 + 12 || f[0] != 'B' || f[1] != 'M') {
    *why = f.size() < 2 || f[0] != 'B' || f[1] != 'M' ? "not a BMP file (no 'BM' signature)"
                                                      : "truncated BMP header";
    return false;
  }
  h->header_size = Le32(&f[14]);
  const uint32_t hs = h->header_size;
  if (hs != 12 && hs != 40 && hs != 52 && hs != 56 && hs != 108 && hs != 124) {
    *why = "unsupported BMP header size " + std::to_string(hs) +
           " (OS/2 2.x or unknown; supported: 12, 40, 52, 56, 108, 124)";
    return false;
  }
  if (14 + static_cast<size_t>(hs) > f.size()) {
    *why = "truncated BMP header (" + std::to_string(hs) + " bytes announced, file has " +
           std::to_string(f.size()) + ")";
    return false;
  }
  const uint8_t* p = &f[14];
  if (hs == 12) {
    h->width = Le16(p + 4);
    h->height = Le16(p + 6);
    h->bpp = Le16(p + 10);
    h->palette_entry = 3;
  } else {
    h->width = static_cast<int32_t>(Le32(p + 4));
    h->height = static_cast<int32_t>(Le32(p + 8));
    h->bpp = Le16(p + 14);
    h->compression = Le32(p + 16);
    h->colours_used = Le32(p + 32);
  }
  h->masks_end = 14 + hs;
  if (h->compression == kBitfields || h->compression == kAlphaBitfields) {
    const uint8_t* m = p + 40;
    if (hs == 40) {
      const size_t n = h->compression == kBitfields ? 12 : 16;
      if (h->masks_end + n > f.size()) {
        *why = "truncated BMP: the colour masks run past the end of the file";
        return false;
      }
      m = &f[h->masks_end];
      h->masks_end += n;
    }
    for (int i = 0; i < 3; i++) h->masks[i] = Le32(m + 4 * i);
    h->has_masks = true;
  }
  if (h->height < 0) {
    h->top_down = true;
    h->height = -h->height;
  }
  if (h->width <= 0 || h->height <= 0) {
    *why = "BMP has no pixels (" + std::to_string(h->width) + "x" + std::to_string(h->height) + ")";
    return false;
  }
  if (h->width > kMaxImageSide || h->height > kMaxImageSide) {
    *why = "BMP of " + std::to_string(h->width) + "x" + std::to_string(h->height) +
           " is larger than " + std::to_string(kMaxImageSide) + " on a side";
    return false;
  }
  const int b = h->bpp;
  if (b != 1 && b != 4 && b != 8 && b != 16 && b != 24 && b != 32) {
    *why = "unsupported BMP bit depth " + std::to_string(b);
    return false;
  }
  const uint32_t c = h->compression;
  const bool ok = c == kRgb || (c == kRle8 && b == 8) || (c == kRle4 && b == 4) ||
                  ((c == kBitfields || c == kAlphaBitfields) && (b == 16 || b == 32));
  if (!ok) {
    *why = c == 4 || c == 5 ? "JPEG/PNG-compressed BMPs are not supported"
                            : "unsupported BMP compression " + std::to_string(c) + " at " +
                                  std::to_string(b) + " bits per pixel";
    return false;
  }
  if ((c == kRle8 || c == kRle4) && h->top_down) {
    *why = "RLE-compressed BMPs cannot be top-down";
    return false;
  }
  return true;
}

// Runs of RLE4/RLE8 codes into one palette index per pixel, rows bottom-up. Pixels the
// stream skips (deltas, early line ends) keep index 0.
bool DecodeRle(const std::vector<uint8_t>& f, size_t at, const Header& h, std::vector<uint8_t>* idx,
               std::string* why) {
  const int64_t w = h.width, rows = h.height;
  const bool four = h.compression == kRle4;
  idx->assign(static_cast<size_t>(w * rows), 0);
  int64_t x = 0, y = 0;
  auto put = [&](uint8_t v) {
    if (x < w && y < rows) (*idx)[static_cast<size_t>(y * w + x)] = v;
    x++;
  };
  size_t i = at;
  while (y < rows) {
    if (i + 2 > f.size()) {
      *why = "truncated RLE data (ends at row " + std::to_string(y) + " of " +
             std::to_string(rows) + ")";
      return false;
    }
    const uint8_t n = f[i], v = f[i + 1];
    i += 2;
    if (n > 0) {
      for (int k = 0; k < n; k++) put(four ? (k % 2 == 0 ? v >> 4 : v & 15) : v);
    } else if (v == 0) {
      x = 0;
      y++;
    } else if (v == 1) {
      break;
    } else if (v == 2) {
      if (i + 2 > f.size()) {
        *why = "truncated RLE delta";
        return false;
      }
      x += f[i];
      y += f[i + 1];
      i += 2;
    } else {
      const size_t bytes = four ? (v + 1) / 2 : v;
      if (i + bytes > f.size()) {
        *why = "truncated RLE literal run";
        return false;
      }
      for (int k = 0; k < v; k++)
        put(four ? (k % 2 == 0 ? f[i + k / 2] >> 4 : f[i + k / 2] & 15) : f[i + k]);
      i += (bytes + 1) & ~size_t{1};  // literal runs are padded to 16 bits
    }
  }
  return true;
}

}  // namespace

AUX_RGBImageRec* DecodeBmp(const std::vector<uint8_t>& f, std::string* why) {
  Header h;
  if (!ParseHeader(f, &h, why)) return nullptr;
  const int w = static_cast<int>(h.width), rows = static_cast<int>(h.height);

  // Palette: between the header (and masks) and the pixels.
  uint8_t palette[256][3] = {};
  const uint32_t off_bits = Le32(&f[10]);
  if (h.bpp <= 8) {
    size_t count = h.colours_used ? h.colours_used : size_t{1} << h.bpp;
    count = std::min(count, size_t{1} << h.bpp);
    size_t limit = f.size();
    if (off_bits > h.masks_end && off_bits <= f.size()) limit = off_bits;
    count = std::min(count, (limit - std::min(limit, h.masks_end)) / h.palette_entry);
    if (count == 0) {
      *why = "palettized BMP without a palette";
      return nullptr;
    }
    for (size_t i = 0; i < count; i++) {
      const uint8_t* e = &f[h.masks_end + i * h.palette_entry];
      palette[i][0] = e[2];
      palette[i][1] = e[1];
      palette[i][2] = e[0];
    }
  }
  size_t data = off_bits;
  if (data == 0) data = h.masks_end + (h.bpp <= 8 ? (size_t{1} << h.bpp) * h.palette_entry : 0);
  if (data >= f.size()) {
    *why = "BMP pixel data offset " + std::to_string(data) + " is past the end of the file (" +
           std::to_string(f.size()) + " bytes)";
    return nullptr;
  }

  std::string oom;
  std::unique_ptr<AUX_RGBImageRec, RecordDeleter> rec(NewRecord(w, rows, &oom));
  if (!rec) {
    *why = oom;
    return nullptr;
  }
  unsigned char* out = rec->data;

  if (h.compression == kRle8 || h.compression == kRle4) {
    std::vector<uint8_t> idx;
    if (!DecodeRle(f, data, h, &idx, why)) return nullptr;
    for (size_t i = 0; i < idx.size(); i++) std::memcpy(out + 3 * i, palette[idx[i]], 3);
    return rec.release();
  }

  const size_t stride = ((static_cast<size_t>(w) * h.bpp + 31) / 32) * 4;
  const size_t last_row = (static_cast<size_t>(w) * h.bpp + 7) / 8;
  const size_t needed = stride * (rows - 1) + last_row;
  if (needed > f.size() - data) {
    *why = "truncated BMP: " + std::to_string(w) + "x" + std::to_string(rows) + " at " +
           std::to_string(h.bpp) + " bits needs " + std::to_string(needed) +
           " bytes of pixels, the file has " + std::to_string(f.size() - data);
    return nullptr;
  }

  Channel ch[3];
  if (h.bpp == 16 || h.bpp == 32) {
    static const uint32_t d16[3] = {0x7C00, 0x03E0, 0x001F};
    static const uint32_t d32[3] = {0xFF0000, 0xFF00, 0xFF};
    for (int c = 0; c < 3; c++) {
      const uint32_t m = h.has_masks ? h.masks[c] : (h.bpp == 16 ? d16[c] : d32[c]);
      if (!MakeChannel(h.bpp == 16 ? (m & 0xFFFF) : m, &ch[c])) {
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%08X", m);
        *why = std::string("BMP colour mask ") + hex + " is not one run of bits";
        return nullptr;
      }
    }
  }

  for (int y = 0; y < rows; y++) {
    const uint8_t* src = &f[data + stride * static_cast<size_t>(h.top_down ? rows - 1 - y : y)];
    unsigned char* dst = out + static_cast<size_t>(y) * w * 3;
    for (int x = 0; x < w; x++, dst += 3) {
      switch (h.bpp) {
        case 1:
        case 4:
        case 8: {
          const int per_byte = 8 / h.bpp;
          const int shift = 8 - h.bpp * (x % per_byte + 1);
          const int i = (src[x / per_byte] >> shift) & ((1 << h.bpp) - 1);
          std::memcpy(dst, palette[i], 3);
          break;
        }
        case 16:
        case 32: {
          const uint32_t px = h.bpp == 16 ? Le16(src + 2 * x) : Le32(src + 4 * x);
          for (int c = 0; c < 3; c++) dst[c] = Extract(ch[c], px);
          break;
        }
        case 24:
          dst[0] = src[3 * x + 2];
          dst[1] = src[3 * x + 1];
          dst[2] = src[3 * x];
          break;
      }
    }
  }
  return rec.release();
}

}  // namespace glgrade::image
