#include "image_file.h"

#include <openssl/evp.h>

#include <OpenImageIO/imageio.h>

namespace glgrade::run {

std::string write_png(const std::string& path, int w, int h, const std::vector<uint8_t>& rgba) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return "cannot create " + path + ": " + OIIO::geterror();
  OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
  // Fast compression: captures are written on every run, and size hardly matters here.
  spec.attribute("png:compressionLevel", 1);
  if (!out->open(path, spec)) return out->geterror();
  if (!out->write_image(OIIO::TypeDesc::UINT8, rgba.data())) return out->geterror();
  if (!out->close()) return out->geterror();
  return "";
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

}  // namespace glgrade::run
