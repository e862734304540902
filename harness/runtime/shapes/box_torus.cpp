// Cube, box and torus, built as the original's drawbox() and doughnut().
#include <GL/glaux.h>

#include <cmath>
#include <utility>

#include "shape_cache.h"

using glgrade::shapes::DrawCached;
using glgrade::shapes::Model;

namespace {

// Axis-aligned box, one normal per face; `type` is GL_QUADS or GL_LINE_LOOP.
void DrawBox(GLdouble x0, GLdouble x1, GLdouble y0, GLdouble y1, GLdouble z0, GLdouble z1,
             GLenum type) {
  static const GLdouble n[6][3] = {{-1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {1.0, 0.0, 0.0},
                                   {0.0, -1.0, 0.0}, {0.0, 0.0, 1.0}, {0.0, 0.0, -1.0}};
  static const GLint faces[6][4] = {{0, 1, 2, 3}, {3, 2, 6, 7}, {7, 6, 5, 4},
                                    {4, 5, 1, 0}, {5, 6, 2, 1}, {7, 4, 0, 3}};
  // Negative sizes give the same box (the original swaps the bounds).
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  if (z0 > z1) std::swap(z0, z1);
  GLdouble v[8][3];
  v[0][0] = v[1][0] = v[2][0] = v[3][0] = x0;
  v[4][0] = v[5][0] = v[6][0] = v[7][0] = x1;
  v[0][1] = v[1][1] = v[4][1] = v[5][1] = y0;
  v[2][1] = v[3][1] = v[6][1] = v[7][1] = y1;
  v[0][2] = v[3][2] = v[4][2] = v[7][2] = z0;
  v[1][2] = v[2][2] = v[5][2] = v[6][2] = z1;
  for (int i = 0; i < 6; i++) {
    glBegin(type);
    for (int k = 0; k < 4; k++) {
      glNormal3dv(n[i]);
      glVertex3dv(v[faces[i][k]]);
    }
    glEnd();
  }
}

// Torus around the z axis: `r` is the tube radius, `R` the distance of the tube's centre from
// the axis. Each quad (or loop) is its own glBegin/glEnd, as in the original.
void Doughnut(GLdouble r, GLdouble R, GLint nsides, GLint rings, GLenum type) {
  const double two_pi = 2.0 * M_PI;
  for (int i = 0; i < rings; i++) {
    const double theta = i * two_pi / rings;
    const double theta1 = (i + 1) * two_pi / rings;
    for (int j = 0; j < nsides; j++) {
      const double phi = j * two_pi / nsides;
      const double phi1 = (j + 1) * two_pi / nsides;
      const double corners[4][2] = {{theta, phi1}, {theta1, phi1}, {theta1, phi}, {theta, phi}};
      glBegin(type);
      for (const auto& c : corners) {
        const double ct = std::cos(c[0]), st = std::sin(c[0]);
        const double cp = std::cos(c[1]), sp = std::sin(c[1]);
        glNormal3d(ct * cp, -st * cp, sp);
        glVertex3d(ct * (R + r * cp), -st * (R + r * cp), r * sp);
      }
      glEnd();
    }
  }
}

}  // namespace

extern "C" {

void APIENTRY auxWireCube(GLdouble size) {
  const double h = size / 2.0;
  DrawCached(Model::kCubeWire, {size, 0, 0}, [=] { DrawBox(-h, h, -h, h, -h, h, GL_LINE_LOOP); });
}

void APIENTRY auxSolidCube(GLdouble size) {
  const double h = size / 2.0;
  DrawCached(Model::kCubeSolid, {size, 0, 0}, [=] { DrawBox(-h, h, -h, h, -h, h, GL_QUADS); });
}

void APIENTRY auxWireBox(GLdouble width, GLdouble height, GLdouble depth) {
  const double w = width / 2.0, h = height / 2.0, d = depth / 2.0;
  DrawCached(Model::kBoxWire, {width, height, depth},
             [=] { DrawBox(-w, w, -h, h, -d, d, GL_LINE_LOOP); });
}

void APIENTRY auxSolidBox(GLdouble width, GLdouble height, GLdouble depth) {
  const double w = width / 2.0, h = height / 2.0, d = depth / 2.0;
  DrawCached(Model::kBoxSolid, {width, height, depth},
             [=] { DrawBox(-w, w, -h, h, -d, d, GL_QUADS); });
}

void APIENTRY auxWireTorus(GLdouble innerRadius, GLdouble outerRadius) {
  DrawCached(Model::kTorusWire, {innerRadius, outerRadius, 0},
             [=] { Doughnut(innerRadius, outerRadius, 5, 10, GL_LINE_LOOP); });
}

void APIENTRY auxSolidTorus(GLdouble innerRadius, GLdouble outerRadius) {
  DrawCached(Model::kTorusSolid, {innerRadius, outerRadius, 0},
             [=] { Doughnut(innerRadius, outerRadius, 8, 15, GL_QUADS); });
}

}  // extern "C"
