// The runtime core's present hook, recorded so tests can see what glFlush/glFinish reported.
#include "flush_hook.h"

#include <GL/gl.h>

namespace glgrade::trace::testing {
std::vector<int> g_flushes;
}

extern "C" void glgrade_rt_on_flush(int is_finish) {
  glgrade::trace::testing::g_flushes.push_back(is_finish);
}

// The runtime core's colour-mask hook: the trace tests only need it to exist.
extern "C" void glgrade_rt_on_color_mask(void) {}

// The runtime core clears in glClear's wrapper's place; without its window, GL's own clear.
extern "C" void glgrade_rt_clear(unsigned mask) {
  glClear(mask);
}
