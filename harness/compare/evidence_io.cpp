#include "harness/compare/evidence_io.h"

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "harness/compare/image_io.h"

namespace glgrade::compare {

std::map<std::string, std::string> write_evidence(const std::string& dir, const Evidence& e) {
  std::filesystem::create_directories(dir);
  std::map<std::string, std::string> paths;
  auto put = [&](const char* name, const cv::Mat& img) {
    if (img.empty()) return;
    const std::string path = (std::filesystem::path(dir) / (std::string(name) + ".png")).string();
    cv::Mat rgba = img;
    if (img.channels() == 1) cv::cvtColor(img, rgba, cv::COLOR_GRAY2RGBA);
    save_png(path, rgba);
    paths[name] = path;
  };
  put("diff", e.diff);
  put("flip", e.flip_heatmap);
  put("side_by_side", e.side_by_side);
  put("error_mask", e.error_mask);
  return paths;
}

}  // namespace glgrade::compare
