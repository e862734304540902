// SGI image files (.rgb, .bw, .rgba, .sgi) as auxRGBImageLoad reads them: verbatim or RLE,
// 8 or 16 bits per channel, 1 to 4 channels (grey is spread to R, G and B; alpha is dropped).
// Rows are stored bottom-up already, which is what the record wants.
#include <algorithm>
#include <cstring>
#include <memory>

#include "image_rec.h"

namespace glgrade::image {
namespace {

constexpr size_t kHeaderBytes = 512;

// Unpacks one RLE row of `width` units starting at `at`, `end` bounding the row's bytes.
bool ExpandRow(const std::vector<uint8_t>& f, size_t at, size_t end, int bpc, int width,
               uint8_t* row, std::string* why) {
  auto unit = [&](size_t pos) { return bpc == 1 ? f[pos] : Be16(&f[pos]); };
  int x = 0;
  size_t i = at;
  while (i + bpc <= end) {
    const unsigned code = unit(i);
    i += bpc;
    const int count = code & 0x7F;
    if (count == 0) return true;
    if (x + count > width) {
      *why = "SGI RLE row decodes to more than " + std::to_string(width) + " pixels";
      return false;
    }
    if (code & 0x80) {
      if (i + static_cast<size_t>(count) * bpc > end) break;
      for (int k = 0; k < count; k++, i += bpc) row[x++] = f[i];  // 16-bit: its high byte
    } else {
      if (i + bpc > end) break;
      const uint8_t v = f[i];  // the high byte of a 16-bit value
      i += bpc;
      std::memset(row + x, v, count);
      x += count;
    }
  }
  if (x == width) return true;  // a full row needs no terminator
  *why = "SGI RLE row runs past its recorded length or the end of the file";
  return false;
}

}  // namespace

AUX_RGBImageRec* DecodeSgi(const std::vector<uint8_t>& f, std::string* why) {
  if (f.size() < kHeaderBytes || Be16(&f[0]) != 474) {
    *why = f.size() >= 2 && Be16(&f[0]) == 474 ? "truncated SGI header"
                                               : "not an SGI image file (no magic number 474)";
    return nullptr;
  }
  const int storage = f[2], bpc = f[3], dimension = Be16(&f[4]);
  int width = Be16(&f[6]), height = Be16(&f[8]), channels = Be16(&f[10]);
  const uint32_t colormap = Be32(&f[104]);
  if (storage > 1 || (bpc != 1 && bpc != 2) || dimension < 1 || dimension > 3) {
    *why = "unsupported SGI storage " + std::to_string(storage) + ", " + std::to_string(bpc) +
           " bytes per channel, dimension " + std::to_string(dimension);
    return nullptr;
  }
  if (colormap != 0) {
    *why = "SGI colour-mapped or dithered images (colormap " + std::to_string(colormap) +
           ") are not supported";
    return nullptr;
  }
  if (dimension == 1) height = 1;
  if (dimension < 3) channels = 1;
  if (width < 1 || height < 1 || channels < 1) {
    *why = "SGI image has no pixels";
    return nullptr;
  }
  if (width > kMaxImageSide || height > kMaxImageSide) {
    *why = "SGI image of " + std::to_string(width) + "x" + std::to_string(height) +
           " is larger than " + std::to_string(kMaxImageSide) + " on a side";
    return nullptr;
  }
  const int used = channels >= 3 ? 3 : 1;

  std::string oom;
  std::unique_ptr<AUX_RGBImageRec, RecordDeleter> rec(NewRecord(width, height, &oom));
  if (!rec) {
    *why = oom;
    return nullptr;
  }
  std::vector<uint8_t> row(static_cast<size_t>(width));
  const size_t rows_total = static_cast<size_t>(height) * channels;

  if (storage == 1 && kHeaderBytes + rows_total * 8 > f.size()) {
    *why = "truncated SGI file: the RLE offset tables run past its end";
    return nullptr;
  }
  const size_t row_bytes = static_cast<size_t>(width) * bpc;
  for (int c = 0; c < used; c++) {
    for (int y = 0; y < height; y++) {
      const size_t r = static_cast<size_t>(c) * height + y;
      if (storage == 0) {
        const size_t at = kHeaderBytes + r * row_bytes;
        if (at + row_bytes > f.size()) {
          *why = "truncated SGI file: channel " + std::to_string(c) + " row " + std::to_string(y) +
                 " lies past its end";
          return nullptr;
        }
        for (int x = 0; x < width; x++) row[x] = f[at + static_cast<size_t>(x) * bpc];
      } else {
        const size_t start = Be32(&f[kHeaderBytes + 4 * r]);
        const size_t length = Be32(&f[kHeaderBytes + 4 * rows_total + 4 * r]);
        if (start >= f.size() || length > f.size() - start) {
          *why = "SGI RLE row (channel " + std::to_string(c) + ", row " + std::to_string(y) +
                 ") lies outside the file";
          return nullptr;
        }
        std::fill(row.begin(), row.end(), 0);
        if (!ExpandRow(f, start, start + length, bpc, width, row.data(), why)) return nullptr;
      }
      unsigned char* dst = rec->data + static_cast<size_t>(y) * width * 3;
      for (int x = 0; x < width; x++) {
        if (used == 1) {
          dst[3 * x] = dst[3 * x + 1] = dst[3 * x + 2] = row[x];
        } else {
          dst[3 * x + c] = row[x];
        }
      }
    }
  }
  return rec.release();
}

}  // namespace glgrade::image
