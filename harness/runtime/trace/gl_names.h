// GL enum values by name, per kind of value: GL reuses numbers across kinds (GL_ZERO, GL_POINTS
// and GL_NO_ERROR are all 0), so a name only makes sense for a known query.
#pragma once

#include <GL/gl.h>

#include <span>
#include <string>

namespace glgrade::trace::names {

struct Named {
  GLenum value;
  const char* name;
};

// The name of `value` in `table`, or its hexadecimal value ("0x1234") when it is not there; for
// internal formats, the legacy component counts 1-4 come back as "1".."4".
std::string of(GLenum value, std::span<const Named> table);

extern const std::span<const Named> kCompareFunc;
extern const std::span<const Named> kFace;
extern const std::span<const Named> kFrontFace;
extern const std::span<const Named> kPolygonMode;
extern const std::span<const Named> kShadeModel;
extern const std::span<const Named> kBlendFactor;
extern const std::span<const Named> kColorMaterialMode;
extern const std::span<const Named> kTexFilter;
extern const std::span<const Named> kTexWrap;
extern const std::span<const Named> kTexEnvMode;
extern const std::span<const Named> kInternalFormat;
extern const std::span<const Named> kMatrixMode;
extern const std::span<const Named> kError;
// Capabilities glIsEnabled reports, except the numbered GL_LIGHTi and GL_CLIP_PLANEi.
extern const std::span<const Named> kCapabilities;

}  // namespace glgrade::trace::names
