#include "image_file.h"

#include <openssl/evp.h>
#include <unistd.h>

#include <filesystem>

#include "harness/compare/image_io.h"

namespace glgrade::run {

// The comparison's PNG writer (libpng, not OpenImageIO: that drags ~250 shared libraries into
// the process and costs most of a second at every start): frames are opaque, so RGB.
std::string write_png(const std::string& path, int w, int h, const std::vector<uint8_t>& rgba) {
  if (rgba.size() != static_cast<size_t>(w) * h * 4) return "pixel buffer does not match the size";
  try {
    // A header over the caller's pixels: nothing is copied, save_png only reads them.
    compare::save_png(path, cv::Mat(h, w, CV_8UC4, const_cast<uint8_t*>(rgba.data())));
    return "";
  } catch (const compare::ImageError& e) {
    return e.what();
  }
}

std::string sha256_hex(const std::vector<uint8_t>& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &n, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned i = 0; i < n; ++i) {
    s += hex[md[i] >> 4];
    s += hex[md[i] & 15];
  }
  return s;
}

std::string frame_key(int w, int h, const std::string& sha256) {
  return std::to_string(w) + "x" + std::to_string(h) + ":" + sha256;
}

std::error_code link_or_copy(const std::string& from, const std::string& to) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_hard_link(from, to, ec);
  if (!ec) return ec;
  if (fs::copy_file(from, to, ec)) return ec;
  std::error_code ignored;
  fs::remove(to, ignored);  // half copied
  return ec;
}

std::string keep_png(const std::string& path, int w, int h, const std::vector<uint8_t>& rgba,
                     const std::string& sha256, const KnownPngs* known) {
  ::unlink(path.c_str());  // a link left there must not be written through (a folder stays)
  if (known) {
    // A known file gone meanwhile is encoded after all.
    if (auto it = known->find(frame_key(w, h, sha256)); it != known->end())
      if (!link_or_copy(it->second, path)) return "";
  }
  return write_png(path, w, h, rgba);
}

}  // namespace glgrade::run
