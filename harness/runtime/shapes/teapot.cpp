// The Newell teapot as the 1993 aux library draws it (see data/teapot-patches.json, whose
// numbers are baked into teapot_data.h at build time).
#include "teapot.h"

#include <GL/glaux.h>

#include "shape_cache.h"
#include "teapot_data.h"

namespace glgrade::shapes {
namespace {

// Patches before this index are the body, lid and rim, mirrored four ways; the handle and
// spout after it only two ways (the JSON's "what").
constexpr int kFourWayPatches = 6;

void Teapot(GLint grid, GLdouble scale, GLenum type) {
  static const float tex[2][2][2] = {{{0, 0}, {1, 0}}, {{0, 1}, {1, 1}}};
  float p[4][4][3], q[4][4][3], r[4][4][3], s[4][4][3];

  // GL_AUTO_NORMAL and GL_NORMALIZE stay the program's business, as in aux (programs that
  // light the teapot enable them themselves). The evaluator state is not saved either: the
  // original disables both maps afterwards and leaves its grid and the last patch's maps.
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_TEXTURE_COORD_2);
  glPushMatrix();
  glRotatef(270.0f, 1.0f, 0.0f, 0.0f);
  glScalef(0.5f * scale, 0.5f * scale, 0.5f * scale);
  glTranslatef(0.0f, 0.0f, -1.5f);
  for (int i = 0; i < GLGRADE_TEAPOT_PATCHES; i++) {
    for (int j = 0; j < 4; j++) {
      for (int k = 0; k < 4; k++) {
        const float* a = kTeapotPoints[kTeapotPatches[i][j * 4 + k]];
        const float* b = kTeapotPoints[kTeapotPatches[i][j * 4 + (3 - k)]];
        for (int l = 0; l < 3; l++) {
          p[j][k][l] = a[l];
          q[j][k][l] = l == 1 ? -b[l] : b[l];
          r[j][k][l] = l == 0 ? -b[l] : b[l];
          s[j][k][l] = l < 2 ? -a[l] : a[l];
        }
      }
    }
    const int copies = i < kFourWayPatches ? 4 : 2;
    float(*const patches[4])[4][3] = {p, q, r, s};
    for (int c = 0; c < copies; c++) {
      glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, &tex[0][0][0]);
      glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patches[c][0][0][0]);
      glMapGrid2f(grid, 0.0f, 1.0f, grid, 0.0f, 1.0f);
      glEvalMesh2(type, 0, grid, 0, grid);
    }
  }
  glPopMatrix();
  glDisable(GL_MAP2_VERTEX_3);
  glDisable(GL_MAP2_TEXTURE_COORD_2);
}

// The original builds each teapot list once, at the size of the first call.
GLuint solid_list = 0;
GLuint wire_list = 0;

void DrawTeapot(GLuint& list, GLint grid, GLdouble scale, GLenum type) {
  if (list != 0) {
    glCallList(list);
    return;
  }
  if (CompilingProgramList() || (list = glGenLists(1)) == 0) {
    Teapot(grid, scale, type);
    return;
  }
  glNewList(list, GL_COMPILE_AND_EXECUTE);
  Teapot(grid, scale, type);
  glEndList();
}

}  // namespace

void ResetTeapot() {
  solid_list = wire_list = 0;
}

}  // namespace glgrade::shapes

extern "C" {

void APIENTRY auxSolidTeapot(GLdouble size) {
  glgrade::shapes::DrawTeapot(glgrade::shapes::solid_list, 14, size, GL_FILL);
}

void APIENTRY auxWireTeapot(GLdouble size) {
  glgrade::shapes::DrawTeapot(glgrade::shapes::wire_list, 10, size, GL_LINE);
}

}  // extern "C"
