// An 800x600 lab-like frame: lit spheres and a quad with smooth shading and anti-aliased edges
// on a glClearColor background, so the benchmark pair has the texture real renders have.
#pragma once

#include <opencv2/core.hpp>

namespace glgrade::compare::bench {

struct SceneParams {
  int dx = 0, dy = 0;          // whole-drawing shift, px
  bool teapot_colour = false;  // recolour one object
  bool drop_small_sphere = false;
  double jitter = 0;  // sub-pixel sample offset: anti-aliasing differences only
};

cv::Mat render_scene(const SceneParams& p);

}  // namespace glgrade::compare::bench
