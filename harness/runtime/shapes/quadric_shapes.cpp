// Sphere, cylinder and cone: GLU quadrics with the original's tessellations.
#include <GL/glaux.h>

#include "shape_cache.h"

using glgrade::shapes::DrawCached;
using glgrade::shapes::Model;
using glgrade::shapes::SharedQuadric;

namespace {

void Sphere(GLdouble radius, GLenum style) {
  GLUquadric* q = SharedQuadric();
  if (!q) return;
  gluQuadricDrawStyle(q, style);
  gluQuadricNormals(q, GLU_SMOOTH);
  gluSphere(q, radius, 16, 16);
}

// The original turns the quadric's +z axis into -y and starts it at y = +1, so the cylinder
// hangs down from y = 1 whatever its height.
void Cylinder(GLdouble radius, GLdouble height, GLenum style) {
  GLUquadric* q = SharedQuadric();
  if (!q) return;
  glPushMatrix();
  glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
  glTranslatef(0.0f, 0.0f, -1.0f);
  gluQuadricDrawStyle(q, style);
  gluQuadricNormals(q, GLU_SMOOTH);
  gluCylinder(q, radius, radius, height, 12, 2);
  glPopMatrix();
}

void Cone(GLdouble base, GLdouble height, GLenum style) {
  GLUquadric* q = SharedQuadric();
  if (!q) return;
  gluQuadricDrawStyle(q, style);
  gluQuadricNormals(q, GLU_SMOOTH);
  gluCylinder(q, base, 0.0, height, 15, 10);
}

}  // namespace

extern "C" {

void APIENTRY auxWireSphere(GLdouble radius) {
  DrawCached(Model::kSphereWire, {radius, 0, 0}, [=] { Sphere(radius, GLU_LINE); });
}

void APIENTRY auxSolidSphere(GLdouble radius) {
  DrawCached(Model::kSphereSolid, {radius, 0, 0}, [=] { Sphere(radius, GLU_FILL); });
}

void APIENTRY auxWireCylinder(GLdouble radius, GLdouble height) {
  DrawCached(Model::kCylinderWire, {radius, height, 0},
             [=] { Cylinder(radius, height, GLU_LINE); });
}

// Cached under the wire id, as in the original: after a wire cylinder of the same size this
// replays the wire one (and the other way round).
void APIENTRY auxSolidCylinder(GLdouble radius, GLdouble height) {
  DrawCached(Model::kCylinderWire, {radius, height, 0},
             [=] { Cylinder(radius, height, GLU_FILL); });
}

void APIENTRY auxWireCone(GLdouble base, GLdouble height) {
  DrawCached(Model::kConeWire, {base, height, 0}, [=] { Cone(base, height, GLU_LINE); });
}

// Shares the wire cone's cache entry, like the solid cylinder.
void APIENTRY auxSolidCone(GLdouble base, GLdouble height) {
  DrawCached(Model::kConeWire, {base, height, 0}, [=] { Cone(base, height, GLU_FILL); });
}

}  // extern "C"
