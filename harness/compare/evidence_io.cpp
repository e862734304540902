#include "harness/compare/evidence_io.h"

#include <filesystem>

#include "harness/compare/image_io.h"

namespace glgrade::compare {

std::map<std::string, std::string> write_evidence(const std::string& dir, const Evidence& e) {
  std::filesystem::create_directories(dir);
  std::map<std::string, std::string> paths;
  auto put = [&](const char* name, const cv::Mat& img) {
    if (img.empty()) return;
    const std::string path = (std::filesystem::path(dir) / (std::string(name) + ".png")).string();
    save_png(path, img);  // the error mask as grey: a quarter of the bytes to compress
    paths[name] = path;
  };
  put("diff", e.diff);
  put("flip", e.flip_heatmap);
  put("side_by_side", e.side_by_side);
  put("error_mask", e.error_mask);
  return paths;
}

}  // namespace glgrade::compare
