#include <cstdlib>

#include "run.h"

namespace glgrade::run {

// The build tree's own parts by default; GLGRADE_RUNTIME_DIR, GLGRADE_INCLUDE_DIR and
// GLGRADE_VRML_RENDERER point elsewhere (an installed copy, a test's own build).
Install Install::from_build() {
  auto env = [](const char* k, const char* fallback) {
    const char* v = std::getenv(k);
    return std::string(v && *v ? v : fallback);
  };
  return {env("GLGRADE_RUNTIME_DIR", GLGRADE_BUILD_RUNTIME_DIR),
          env("GLGRADE_INCLUDE_DIR", GLGRADE_SOURCE_INCLUDE_DIR),
          env("GLGRADE_VRML_RENDERER", GLGRADE_BUILD_VRML_RENDERER)};
}

}  // namespace glgrade::run
