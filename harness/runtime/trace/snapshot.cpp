// The state snapshot: only glGet*/glIsEnabled queries, so taking it changes nothing but GL's
// error flag (which it reports).
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>

#include "gl_names.h"
#include "trace.h"

namespace glgrade::trace {
namespace {

using names::of;
using nlohmann::json;

// Floats as their shortest 7-digit decimal, so 0.1f reads 0.1 and not 0.10000000149011612;
// the JSON is diffed and read by people, and no rubric needs more precision.
double tidy(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", v);
  return std::strtod(buf, nullptr);
}

template <typename T>
json array(std::span<const T> values) {
  json a = json::array();
  for (T v : values) a.push_back(tidy(v));
  return a;
}

json floats(GLenum pname, int n) {
  GLfloat v[16] = {};
  glGetFloatv(pname, v);
  return array<GLfloat>({v, static_cast<std::size_t>(n)});
}

GLint integer(GLenum pname) {
  GLint v = 0;
  glGetIntegerv(pname, &v);
  return v;
}

std::string enum_of(GLenum pname, std::span<const names::Named> table) {
  return of(static_cast<GLenum>(integer(pname)), table);
}

bool boolean(GLenum pname) {
  GLboolean v = GL_FALSE;
  glGetBooleanv(pname, &v);
  return v == GL_TRUE;
}

json light(GLenum l) {
  auto get = [l](GLenum pname, int n) {
    GLfloat v[4] = {};
    glGetLightfv(l, pname, v);
    return n == 1 ? json(tidy(v[0])) : array<GLfloat>({v, static_cast<std::size_t>(n)});
  };
  return {
      {"position", get(GL_POSITION, 4)},
      {"ambient", get(GL_AMBIENT, 4)},
      {"diffuse", get(GL_DIFFUSE, 4)},
      {"specular", get(GL_SPECULAR, 4)},
      {"spot_direction", get(GL_SPOT_DIRECTION, 3)},
      {"spot_cutoff", get(GL_SPOT_CUTOFF, 1)},
      {"spot_exponent", get(GL_SPOT_EXPONENT, 1)},
      {"attenuation",
       {{"constant", get(GL_CONSTANT_ATTENUATION, 1)},
        {"linear", get(GL_LINEAR_ATTENUATION, 1)},
        {"quadratic", get(GL_QUADRATIC_ATTENUATION, 1)}}},
  };
}

json material(GLenum face) {
  auto get = [face](GLenum pname, int n) {
    GLfloat v[4] = {};
    glGetMaterialfv(face, pname, v);
    return n == 1 ? json(tidy(v[0])) : array<GLfloat>({v, static_cast<std::size_t>(n)});
  };
  return {
      {"ambient", get(GL_AMBIENT, 4)},     {"diffuse", get(GL_DIFFUSE, 4)},
      {"specular", get(GL_SPECULAR, 4)},   {"emission", get(GL_EMISSION, 4)},
      {"shininess", get(GL_SHININESS, 1)},
  };
}

json texture() {
  auto param = [](GLenum pname, std::span<const names::Named> table) {
    GLint v = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, pname, &v);
    return of(static_cast<GLenum>(v), table);
  };
  auto level0 = [](GLenum pname) {
    GLint v = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pname, &v);
    return v;
  };
  GLfloat border_color[4] = {};
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border_color);
  GLint env_mode = 0;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &env_mode);
  return {
      {"binding_2d", integer(GL_TEXTURE_BINDING_2D)},
      {"min_filter", param(GL_TEXTURE_MIN_FILTER, names::kTexFilter)},
      {"mag_filter", param(GL_TEXTURE_MAG_FILTER, names::kTexFilter)},
      {"wrap_s", param(GL_TEXTURE_WRAP_S, names::kTexWrap)},
      {"wrap_t", param(GL_TEXTURE_WRAP_T, names::kTexWrap)},
      {"border_color", array<GLfloat>(border_color)},
      {"env_mode", of(static_cast<GLenum>(env_mode), names::kTexEnvMode)},
      {"width", level0(GL_TEXTURE_WIDTH)},
      {"height", level0(GL_TEXTURE_HEIGHT)},
      {"border", level0(GL_TEXTURE_BORDER)},
      {"internal_format",
       of(static_cast<GLenum>(level0(GL_TEXTURE_INTERNAL_FORMAT)), names::kInternalFormat)},
  };
}

std::string numbered(const char* prefix, int i) {
  return prefix + std::to_string(i);
}

}  // namespace

json state_snapshot() {
  if (OSMesaGetCurrentContext() == nullptr) return {{"no_context", true}};
  // Between glBegin and glEnd GL rejects every query (glGetError included) and leaves the
  // outputs untouched: detect that with a value GL_MATRIX_MODE can never have.
  GLint probe = -1;
  glGetIntegerv(GL_MATRIX_MODE, &probe);
  if (probe == -1) return {{"inside_begin_end", true}};
  json s = json::object();
  // Before the other queries: they are all valid, so the flag is still the student's.
  s["error"] = of(glGetError(), names::kError);

  json enabled = json::array();
  for (const names::Named& cap : names::kCapabilities) {
    if (glIsEnabled(cap.value)) enabled.push_back(cap.name);
  }
  json lights = json::object();
  for (int i = 0; i < integer(GL_MAX_LIGHTS); ++i) {
    if (!glIsEnabled(GL_LIGHT0 + i)) continue;
    enabled.push_back(numbered("GL_LIGHT", i));
    lights[numbered("GL_LIGHT", i)] = light(GL_LIGHT0 + i);
  }
  json planes = json::object();
  for (int i = 0; i < integer(GL_MAX_CLIP_PLANES); ++i) {
    if (!glIsEnabled(GL_CLIP_PLANE0 + i)) continue;
    enabled.push_back(numbered("GL_CLIP_PLANE", i));
    GLdouble eq[4] = {};
    glGetClipPlane(GL_CLIP_PLANE0 + i, eq);
    planes[numbered("GL_CLIP_PLANE", i)] = array<GLdouble>(eq);
  }
  s["enabled"] = std::move(enabled);
  s["lights"] = std::move(lights);
  s["clip_planes"] = std::move(planes);

  s["depth"] = {{"func", enum_of(GL_DEPTH_FUNC, names::kCompareFunc)},
                {"mask", boolean(GL_DEPTH_WRITEMASK)}};
  s["cull_face_mode"] = enum_of(GL_CULL_FACE_MODE, names::kFace);
  s["front_face"] = enum_of(GL_FRONT_FACE, names::kFrontFace);
  GLint polygon_mode[2] = {};
  glGetIntegerv(GL_POLYGON_MODE, polygon_mode);
  s["polygon_mode"] = {{"front", of(polygon_mode[0], names::kPolygonMode)},
                       {"back", of(polygon_mode[1], names::kPolygonMode)}};
  s["shade_model"] = enum_of(GL_SHADE_MODEL, names::kShadeModel);
  s["blend"] = {{"src", enum_of(GL_BLEND_SRC, names::kBlendFactor)},
                {"dst", enum_of(GL_BLEND_DST, names::kBlendFactor)}};

  s["light_model"] = {{"ambient", floats(GL_LIGHT_MODEL_AMBIENT, 4)},
                      {"local_viewer", boolean(GL_LIGHT_MODEL_LOCAL_VIEWER)},
                      {"two_side", boolean(GL_LIGHT_MODEL_TWO_SIDE)}};
  s["material"] = {{"front", material(GL_FRONT)}, {"back", material(GL_BACK)}};
  s["color_material"] = {{"face", enum_of(GL_COLOR_MATERIAL_FACE, names::kFace)},
                         {"mode", enum_of(GL_COLOR_MATERIAL_PARAMETER, names::kColorMaterialMode)}};
  s["current_color"] = floats(GL_CURRENT_COLOR, 4);

  s["matrices"] = {{"modelview", floats(GL_MODELVIEW_MATRIX, 16)},
                   {"projection", floats(GL_PROJECTION_MATRIX, 16)},
                   {"texture", floats(GL_TEXTURE_MATRIX, 16)}};
  s["matrix_mode"] = enum_of(GL_MATRIX_MODE, names::kMatrixMode);
  GLint viewport[4] = {};
  glGetIntegerv(GL_VIEWPORT, viewport);
  s["viewport"] = viewport;
  s["clear_color"] = floats(GL_COLOR_CLEAR_VALUE, 4);
  s["texture"] = texture();
  s["point_size"] = floats(GL_POINT_SIZE, 1)[0];
  s["line_width"] = floats(GL_LINE_WIDTH, 1)[0];

  // A query GL rejected means some values above are defaults, not state: say so.
  if (GLenum e = glGetError(); e != GL_NO_ERROR) s["snapshot_query_error"] = of(e, names::kError);
  return s;
}

}  // namespace glgrade::trace
