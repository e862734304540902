// Icosahedron, octahedron and tetrahedron of the given circumradius, and the dodecahedron the
// original draws at radius / 1.73 (its vertices lie at sqrt(3), so the result has about the
// given circumradius too). Every face gets one normal; faces are wound counter-clockwise seen
// from outside so that culling and lighting agree with the GLU shapes.
#include <GL/glaux.h>

#include <cmath>

#include "shape_cache.h"

using glgrade::shapes::DrawCached;
using glgrade::shapes::Model;

namespace {

using Vec = std::array<double, 3>;

Vec Sub(const Vec& a, const Vec& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec Cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double Dot(const Vec& a, const Vec& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Emits one convex face centred away from the origin. `type` is GL_TRIANGLES, GL_TRIANGLE_FAN
// or GL_LINE_LOOP.
void Face(const Vec* verts, const int* idx, int n, double scale, GLenum type) {
  Vec normal = Cross(Sub(verts[idx[1]], verts[idx[0]]), Sub(verts[idx[2]], verts[idx[1]]));
  Vec centre{0, 0, 0};
  for (int i = 0; i < n; i++)
    for (int c = 0; c < 3; c++) centre[c] += verts[idx[i]][c];
  const bool flip = Dot(normal, centre) < 0;
  if (flip) normal = {-normal[0], -normal[1], -normal[2]};
  const double len = std::sqrt(Dot(normal, normal));
  if (len > 0)
    for (double& c : normal) c /= len;
  glBegin(type);
  glNormal3dv(normal.data());
  for (int i = 0; i < n; i++) {
    const Vec& v = verts[idx[flip ? n - 1 - i : i]];
    glVertex3d(v[0] * scale, v[1] * scale, v[2] * scale);
  }
  glEnd();
}

void Icosahedron(double radius, GLenum type) {
  const double x = 0.525731112119133606, z = 0.850650808352039932;
  static const Vec v[12] = {{-x, 0, z}, {x, 0, z},  {-x, 0, -z}, {x, 0, -z},
                            {0, z, x},  {0, z, -x}, {0, -z, x},  {0, -z, -x},
                            {z, x, 0},  {-z, x, 0}, {z, -x, 0},  {-z, -x, 0}};
  static const int f[20][3] = {{0, 4, 1},  {0, 9, 4},  {9, 5, 4},  {4, 5, 8},  {4, 8, 1},
                               {8, 10, 1}, {8, 3, 10}, {5, 3, 8},  {5, 2, 3},  {2, 7, 3},
                               {7, 10, 3}, {7, 6, 10}, {7, 11, 6}, {11, 0, 6}, {0, 1, 6},
                               {6, 1, 10}, {9, 0, 11}, {9, 11, 2}, {9, 2, 5},  {7, 2, 11}};
  for (const auto& face : f) Face(v, face, 3, radius, type);
}

void Octahedron(double radius, GLenum type) {
  static const Vec v[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const int f[8][3] = {{0, 4, 2}, {1, 2, 4}, {0, 3, 4}, {1, 4, 3},
                              {0, 2, 5}, {1, 5, 2}, {0, 5, 3}, {1, 3, 5}};
  for (const auto& face : f) Face(v, face, 3, radius, type);
}

void Tetrahedron(double radius, GLenum type) {
  const double t = 1.0 / std::sqrt(3.0);  // puts the corners of the cube at distance 1
  const Vec v[4] = {{t, t, t}, {t, -t, -t}, {-t, t, -t}, {-t, -t, t}};
  static const int f[4][3] = {{0, 1, 3}, {2, 1, 0}, {3, 2, 0}, {1, 2, 3}};
  for (const auto& face : f) Face(v, face, 3, radius, type);
}

void Dodecahedron(double radius, GLenum type) {
  const double alpha = std::sqrt(2.0 / (3.0 + std::sqrt(5.0)));
  const double beta = 1.0 + std::sqrt(6.0 / (3.0 + std::sqrt(5.0)) - 2.0 +
                                      2.0 * std::sqrt(2.0 / (3.0 + std::sqrt(5.0))));
  const Vec v[20] = {{-alpha, 0, beta}, {alpha, 0, beta},   {-1, -1, -1},       {-1, -1, 1},
                     {-1, 1, -1},       {-1, 1, 1},         {1, -1, -1},        {1, -1, 1},
                     {1, 1, -1},        {1, 1, 1},          {beta, alpha, 0},   {beta, -alpha, 0},
                     {-beta, alpha, 0}, {-beta, -alpha, 0}, {-alpha, 0, -beta}, {alpha, 0, -beta},
                     {0, beta, alpha},  {0, beta, -alpha},  {0, -beta, alpha},  {0, -beta, -alpha}};
  static const int f[12][5] = {{0, 1, 9, 16, 5},   {1, 0, 3, 18, 7},   {1, 7, 11, 10, 9},
                               {11, 7, 18, 19, 6}, {8, 17, 16, 9, 10}, {2, 14, 15, 6, 19},
                               {2, 13, 12, 4, 14}, {2, 19, 18, 3, 13}, {3, 0, 5, 12, 13},
                               {6, 15, 8, 10, 11}, {4, 17, 8, 15, 14}, {4, 12, 5, 16, 17}};
  // The original scales with the matrix rather than the vertices, which also scales the
  // normals seen by lighting (without GL_NORMALIZE); keep that.
  const double sc = radius / 1.73;
  glPushMatrix();
  glScaled(sc, sc, sc);
  for (const auto& face : f) Face(v, face, 5, 1.0, type);
  glPopMatrix();
}

}  // namespace

extern "C" {

void APIENTRY auxWireIcosahedron(GLdouble radius) {
  DrawCached(Model::kIcosahedronWire, {radius, 0, 0}, [=] { Icosahedron(radius, GL_LINE_LOOP); });
}
void APIENTRY auxSolidIcosahedron(GLdouble radius) {
  DrawCached(Model::kIcosahedronSolid, {radius, 0, 0}, [=] { Icosahedron(radius, GL_TRIANGLES); });
}
void APIENTRY auxWireOctahedron(GLdouble radius) {
  DrawCached(Model::kOctahedronWire, {radius, 0, 0}, [=] { Octahedron(radius, GL_LINE_LOOP); });
}
void APIENTRY auxSolidOctahedron(GLdouble radius) {
  DrawCached(Model::kOctahedronSolid, {radius, 0, 0}, [=] { Octahedron(radius, GL_TRIANGLES); });
}
void APIENTRY auxWireTetrahedron(GLdouble radius) {
  DrawCached(Model::kTetrahedronWire, {radius, 0, 0}, [=] { Tetrahedron(radius, GL_LINE_LOOP); });
}
void APIENTRY auxSolidTetrahedron(GLdouble radius) {
  DrawCached(Model::kTetrahedronSolid, {radius, 0, 0}, [=] { Tetrahedron(radius, GL_TRIANGLES); });
}
void APIENTRY auxWireDodecahedron(GLdouble radius) {
  DrawCached(Model::kDodecahedronWire, {radius, 0, 0}, [=] { Dodecahedron(radius, GL_LINE_LOOP); });
}
void APIENTRY auxSolidDodecahedron(GLdouble radius) {
  DrawCached(Model::kDodecahedronSolid, {radius, 0, 0},
             [=] { Dodecahedron(radius, GL_TRIANGLE_FAN); });
}

}  // extern "C"
