#include "harness/compare/image_io.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace glgrade::compare {
namespace {

// libpng reports errors by longjmp to the setjmp of the function that called it. The functions
// that call setjmp below hold nothing with a destructor, so the jump skips no C++ clean-up;
// the message is kept here for the ImageError thrown afterwards.
struct Codec {
  explicit Codec(bool write);
  ~Codec() {
    if (write) {
      png_destroy_write_struct(&png, &info);
    } else {
      png_destroy_read_struct(&png, &info, nullptr);
    }
  }
  Codec(const Codec&) = delete;
  Codec& operator=(const Codec&) = delete;
  bool write;
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = "";
};

void on_error(png_structp png, png_const_charp msg) {
  auto* c = static_cast<Codec*>(png_get_error_ptr(png));
  std::snprintf(c->message, sizeof c->message, "%s", msg);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // e.g. "known incorrect sRGB profile"

Codec::Codec(bool w) : write(w) {
  png = write ? png_create_write_struct(PNG_LIBPNG_VER_STRING, this, on_error, on_warning)
              : png_create_read_struct(PNG_LIBPNG_VER_STRING, this, on_error, on_warning);
  info = png ? png_create_info_struct(png) : nullptr;
  // Every size a PNG header can state reaches our own cap check, with its clearer message.
  if (png && !write) png_set_user_limits(png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
}

using File = std::unique_ptr<FILE, int (*)(FILE*)>;

File open_file(const std::string& path, const char* mode) {
  return File(std::fopen(path.c_str(), mode), std::fclose);
}

// Reads the header and sets up the conversion to RGBA8. False (with c.message) on a libpng error.
bool read_header(Codec& c, FILE* f, png_uint_32& w, png_uint_32& h) {
  if (setjmp(png_jmpbuf(c.png))) return false;
  png_init_io(c.png, f);
  png_set_sig_bytes(c.png, 8);
  png_read_info(c.png, c.info);
  w = png_get_image_width(c.png, c.info);
  h = png_get_image_height(c.png, c.info);
  const int type = png_get_color_type(c.png, c.info);
  png_set_expand(c.png);  // palette -> RGB, grey < 8 bits -> 8, tRNS -> alpha
  png_set_scale_16(c.png);
  if (!(type & PNG_COLOR_MASK_COLOR)) png_set_gray_to_rgb(c.png);
  if (!(type & PNG_COLOR_MASK_ALPHA)) png_set_add_alpha(c.png, 0xFF, PNG_FILLER_AFTER);
  png_set_interlace_handling(c.png);
  png_read_update_info(c.png, c.info);
  return true;
}

bool read_rows(Codec& c, png_bytepp rows) {
  if (setjmp(png_jmpbuf(c.png))) return false;
  png_read_image(c.png, rows);
  png_read_end(c.png, nullptr);
  return true;
}

bool write_rows(Codec& c, FILE* f, const cv::Mat& image, int colour_type, bool strip_alpha) {
  if (setjmp(png_jmpbuf(c.png))) return false;
  png_init_io(c.png, f);
  png_set_compression_level(c.png, 1);
  // SUB rather than none: 30% smaller at about the same speed, flat colours being most of a
  // render. zlib's output buffer at 64 KiB instead of 8: 244 lab frames and evidence images
  // 362 -> 300 ms, the same bytes; RGB for opaque images, 421 -> 362 (bench/README.md, "One PNG
  // writer").
  png_set_compression_buffer_size(c.png, 64 << 10);
  png_set_filter(c.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(c.png, c.info, png_uint_32(image.cols), png_uint_32(image.rows), 8, colour_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(c.png, c.info);
  if (strip_alpha) png_set_filler(c.png, 0, PNG_FILLER_AFTER);
  for (int y = 0; y < image.rows; ++y) png_write_row(c.png, image.ptr<uint8_t>(y));
  png_write_end(c.png, nullptr);
  return true;
}

bool opaque(const cv::Mat& rgba) {
  for (int y = 0; y < rgba.rows; ++y) {
    const uint8_t* p = rgba.ptr<uint8_t>(y);
    uint8_t all = 0xFF;
    for (int x = 0; x < rgba.cols; ++x) all &= p[4 * x + 3];
    if (all != 0xFF) return false;
  }
  return true;
}

}  // namespace

cv::Mat load_rgba8(const std::string& path) {
  const File f = open_file(path, "rb");
  if (!f) throw ImageError("cannot read image '" + path + "': " + std::strerror(errno));
  png_byte signature[8];
  if (std::fread(signature, 1, 8, f.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    throw ImageError("image '" + path + "' is not a PNG file (glgrade compare reads PNG only)");
  }
  Codec c(false);
  if (!c.info) throw ImageError("cannot read image '" + path + "': libpng could not start");
  png_uint_32 w = 0, h = 0;
  if (!read_header(c, f.get(), w, h)) {
    throw ImageError("cannot decode image '" + path + "': " + c.message);
  }
  if (w > kMaxImageSide || h > kMaxImageSide || int64_t{w} * h > kMaxImagePixels) {
    throw ImageError("image '" + path + "' is " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels, more than glgrade compares (at most " +
                     std::to_string(kMaxImageSide) + " px a side and " +
                     std::to_string(kMaxImagePixels) + " pixels)");
  }
  if (png_get_rowbytes(c.png, c.info) != size_t{w} * 4) {
    throw ImageError("cannot decode image '" + path + "': unexpected row layout");
  }
  cv::Mat out(int(h), int(w), CV_8UC4);
  std::vector<png_bytep> rows(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = out.ptr<uint8_t>(int(y));
  if (!read_rows(c, rows.data())) {
    throw ImageError("cannot decode image '" + path + "': " + c.message);
  }
  return out;
}

void save_png(const std::string& path, const cv::Mat& image) {
  if (image.depth() != CV_8U || image.channels() == 2 || image.channels() > 4 || image.empty()) {
    throw ImageError("cannot write '" + path + "': not an 8-bit grey, RGB or RGBA image");
  }
  const int channels = image.channels();
  const bool strip_alpha = channels == 4 && opaque(image);
  const int colour_type = channels == 1                  ? PNG_COLOR_TYPE_GRAY
                          : channels == 3 || strip_alpha ? PNG_COLOR_TYPE_RGB
                                                         : PNG_COLOR_TYPE_RGBA;
  File f = open_file(path, "wb");
  if (!f) throw ImageError("cannot create '" + path + "': " + std::strerror(errno));
  Codec c(true);
  if (!c.info) throw ImageError("cannot write '" + path + "': libpng could not start");
  const bool written = write_rows(c, f.get(), image, colour_type, strip_alpha);
  if (std::fclose(f.release()) != 0 || !written) {
    throw ImageError("cannot write '" + path + "': " + (*c.message ? c.message : "I/O error"));
  }
}

}  // namespace glgrade::compare
