// Synthetic frames for the comparison tests: small, anti-aliased (4x4 supersampling), with a
// scene drawn through a view so shifts, mirrors and scales are exact.
#pragma once

#include <array>
#include <functional>
#include <opencv2/core.hpp>
#include <optional>

namespace glgrade::compare::synth {

using Rgb = std::array<int, 3>;
// Colour of the scene at a point (scene units), or nullopt for background.
using Scene = std::function<std::optional<Rgb>(double x, double y)>;

struct View {
  double cx, cy;          // pixel position of the scene origin
  double sx = 1, sy = 1;  // pixels per scene unit (negative = mirrored)
};

inline cv::Mat render(int w, int h, const View& v, const Scene& scene, Rgb bg = {0, 0, 0}) {
  cv::Mat img(h, w, CV_8UC4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double acc[3] = {0, 0, 0};
      for (int s = 0; s < 16; ++s) {
        const double px = x + (s % 4 + 0.5) / 4, py = y + (s / 4 + 0.5) / 4;
        const auto c = scene((px - v.cx) / v.sx, (py - v.cy) / v.sy).value_or(bg);
        for (int k = 0; k < 3; ++k) acc[k] += c[k];
      }
      cv::Vec4b& p = img.at<cv::Vec4b>(y, x);
      for (int k = 0; k < 3; ++k) p[k] = uint8_t(acc[k] / 16 + 0.5);
      p[3] = 255;
    }
  }
  return img;
}

struct Shapes {
  Rgb box{200, 160, 40};
  Rgb ball{40, 160, 220};
  bool with_ball = true;
  bool extra_ball = false;
};

// An asymmetric drawing: a box, and a ball up and to the right of it.
inline Scene scene(Shapes s = {}) {
  return [s](double x, double y) -> std::optional<Rgb> {
    if (s.with_ball && (x - 35) * (x - 35) + (y + 10) * (y + 10) <= 18 * 18) return s.ball;
    if (s.extra_ball && (x + 70) * (x + 70) + (y + 45) * (y + 45) <= 10 * 10) return s.ball;
    if (x >= -50 && x <= 10 && y >= -30 && y <= 30) return s.box;
    return std::nullopt;
  };
}

inline cv::Mat frame(Shapes s = {}, View v = {100, 75}) {
  return render(200, 150, v, scene(s));
}

}  // namespace glgrade::compare::synth
