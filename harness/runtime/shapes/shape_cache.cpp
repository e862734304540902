#include "shape_cache.h"

#include <GL/glu.h>

#include <map>
#include <tuple>

#include "rt_shapes.h"
#include "teapot.h"

namespace glgrade::shapes {
namespace {

// A program animating a shape's size compiles a new list every frame; past this many we draw
// without caching, which looks the same and keeps memory bounded.
constexpr size_t kMaxCachedLists = 4096;

using Key = std::tuple<Model, double, double, double>;

std::map<Key, GLuint>& Cache() {
  static std::map<Key, GLuint> cache;
  return cache;
}

}  // namespace

bool CompilingProgramList() {
  GLint index = 0;
  glGetIntegerv(GL_LIST_INDEX, &index);
  return index != 0;
}

void DrawCached(Model model, const Params& params, const std::function<void()>& draw) {
  auto& cache = Cache();
  const Key key{model, params[0], params[1], params[2]};
  if (auto it = cache.find(key); it != cache.end()) {
    // A program that deletes lists it did not make (glDeleteLists(1, 100) at cleanup) gets
    // the shape rebuilt rather than silently missing.
    if (glIsList(it->second)) {
      glCallList(it->second);
      return;
    }
    cache.erase(it);
  }
  if (CompilingProgramList() || cache.size() >= kMaxCachedLists) {
    draw();
    return;
  }
  const GLuint list = glGenLists(1);
  if (list == 0) {
    draw();
    return;
  }
  // As the original: the first draw is executed while its list is compiled. On Mesa that frame
  // differs from a replay of the list (lit faces by up to 26/255), and a real GLAUX program's
  // first frame is the executed one.
  glNewList(list, GL_COMPILE_AND_EXECUTE);
  draw();
  glEndList();
  cache.emplace(key, list);
}

GLUquadric* SharedQuadric() {
  static GLUquadric* quadric = gluNewQuadric();
  return quadric;
}

void ResetCache() {
  Cache().clear();
}

}  // namespace glgrade::shapes

extern "C" void glgrade_rt_shapes_reset(void) {
  glgrade::shapes::ResetCache();
  glgrade::shapes::ResetTeapot();
}
