#include "scene.h"

#include <algorithm>
#include <cmath>

namespace glgrade::compare::bench {
namespace {

struct Rgb {
  double r, g, b;
};

// Lambert + ambient shading of a sphere seen head-on, light from the upper left.
bool sphere(double x, double y, double cx, double cy, double rad, Rgb albedo, Rgb& out) {
  const double u = (x - cx) / rad, v = (y - cy) / rad, d = u * u + v * v;
  if (d > 1) return false;
  const double w = std::sqrt(1 - d);
  const double lambert = std::max(0.0, (-0.4 * u - 0.5 * v + 0.77 * w));
  const double k = 0.15 + 0.85 * lambert;
  out = {albedo.r * k, albedo.g * k, albedo.b * k};
  return true;
}

}  // namespace

cv::Mat render_scene(const SceneParams& p) {
  const int w = 800, h = 600;
  cv::Mat img(h, w, CV_8UC4);
  const Rgb bg{25, 25, 40};
  const Rgb big{200, 60, 50}, small{40, 180, 90};
  const Rgb quad = p.teapot_colour ? Rgb{60, 90, 210} : Rgb{220, 190, 60};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      Rgb acc{0, 0, 0};
      for (int s = 0; s < 4; ++s) {  // 2x2 supersampling for anti-aliased edges
        const double sx = x + 0.25 + p.jitter + 0.5 * (s % 2) - p.dx;
        const double sy = y + 0.25 + p.jitter + 0.5 * (s / 2) - p.dy;
        Rgb c = bg;
        if (sphere(sx, sy, 300, 300, 140, big, c)) {
        } else if (!p.drop_small_sphere && sphere(sx, sy, 560, 200, 60, small, c)) {
        } else if (sx > 480 && sx < 700 && sy > 330 && sy < 330 + (sx - 480) * 0.9) {
          const double shade = 0.6 + 0.4 * (sx - 480) / 220;  // Gouraud-like ramp
          c = {quad.r * shade, quad.g * shade, quad.b * shade};
        }
        acc = {acc.r + c.r / 4, acc.g + c.g / 4, acc.b + c.b / 4};
      }
      img.at<cv::Vec4b>(y, x) = {cv::saturate_cast<uint8_t>(acc.r),
                                 cv::saturate_cast<uint8_t>(acc.g),
                                 cv::saturate_cast<uint8_t>(acc.b), 255};
    }
  }
  return img;
}

}  // namespace glgrade::compare::bench
