// The four aux image entry points and what they share.
#include <GL/glaux.h>

#include <cstring>

#include "image_rec.h"
#include "rt_log.h"
#include "win_path.h"

namespace glgrade::image {

AUX_RGBImageRec* NewRecord(int width, int height, std::string* why) {
  auto* rec = static_cast<AUX_RGBImageRec*>(std::malloc(sizeof(AUX_RGBImageRec)));
  const size_t bytes = static_cast<size_t>(width) * static_cast<size_t>(height) * 3;
  unsigned char* data = rec ? static_cast<unsigned char*>(std::calloc(bytes, 1)) : nullptr;
  if (!data) {
    std::free(rec);
    *why = "out of memory for a " + std::to_string(width) + "x" + std::to_string(height) + " image";
    return nullptr;
  }
  rec->sizeX = width;
  rec->sizeY = height;
  rec->data = data;
  return rec;
}

AUX_RGBImageRec* LoadImageFile(const char* api, const std::string& path,
                               AUX_RGBImageRec* (*decode)(const std::vector<uint8_t>&,
                                                          std::string*)) {
  std::string resolved, why, note;
  if (!ResolveProgramPath(path, &resolved, &why, &note)) {
    glgrade_rt_log("%s(\"%s\"): %s; returning NULL", api, path.c_str(), why.c_str());
    return nullptr;
  }
  if (!note.empty()) glgrade_rt_log("%s(\"%s\"): %s", api, path.c_str(), note.c_str());
  std::vector<uint8_t> bytes;
  if (!ReadWholeFile(resolved, kMaxImageFileBytes, &bytes, &why)) {
    glgrade_rt_log("%s(\"%s\"): %s; returning NULL", api, path.c_str(), why.c_str());
    return nullptr;
  }
  AUX_RGBImageRec* rec = decode(bytes, &why);
  if (!rec) glgrade_rt_log("%s(\"%s\"): %s; returning NULL", api, path.c_str(), why.c_str());
  return rec;
}

}  // namespace glgrade::image

using glgrade::image::AnsiToUtf8;
using glgrade::image::LoadImageFile;
using glgrade::image::WideToUtf8;

extern "C" {

AUX_RGBImageRec* APIENTRY auxDIBImageLoadA(LPCSTR file) {
  if (!file) {
    glgrade_rt_log("auxDIBImageLoad(NULL): no file name; returning NULL");
    return nullptr;
  }
  return LoadImageFile("auxDIBImageLoad", AnsiToUtf8(file), glgrade::image::DecodeBmp);
}

AUX_RGBImageRec* APIENTRY auxDIBImageLoadW(LPCWSTR file) {
  if (!file) {
    glgrade_rt_log("auxDIBImageLoadW(NULL): no file name; returning NULL");
    return nullptr;
  }
  return LoadImageFile("auxDIBImageLoadW", WideToUtf8(file), glgrade::image::DecodeBmp);
}

AUX_RGBImageRec* APIENTRY auxRGBImageLoadA(LPCSTR file) {
  if (!file) {
    glgrade_rt_log("auxRGBImageLoad(NULL): no file name; returning NULL");
    return nullptr;
  }
  return LoadImageFile("auxRGBImageLoad", AnsiToUtf8(file), glgrade::image::DecodeSgi);
}

AUX_RGBImageRec* APIENTRY auxRGBImageLoadW(LPCWSTR file) {
  if (!file) {
    glgrade_rt_log("auxRGBImageLoadW(NULL): no file name; returning NULL");
    return nullptr;
  }
  return LoadImageFile("auxRGBImageLoadW", WideToUtf8(file), glgrade::image::DecodeSgi);
}

}  // extern "C"
