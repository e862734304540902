// The regular solids have the circumradius they are given (the dodecahedron, drawn at
// radius / 1.73, about that too), and their solid faces face outwards.
#include <GL/glaux.h>

#include <cmath>

#include "gl_fixture.h"

namespace {

class PlatonicTest : public GlTest {};

constexpr double kRadius = 1.5;

// Orthographic along z: the farthest lit pixel from the centre is the projection of a vertex
// lying in the image plane, i.e. at the circumradius. `rotate` puts one there.
double DrawnRadius(GlTest* t, void (*shape)(GLdouble), void (*rotate)()) {
  if (rotate) rotate();
  shape(kRadius);
  return t->MaxLitRadius() / GlTest::kPixelsPerUnit;
}

void TetrahedronVertexOntoX() {
  // (1,1,1)/sqrt(3) onto +x: about (1,1,1) x (1,0,0) by the angle between them.
  glRotated(std::acos(1 / std::sqrt(3.0)) * 180 / M_PI, 0, 1, -1);
}

TEST_F(PlatonicTest, IcosahedronHasItsCircumradius) {
  EXPECT_NEAR(DrawnRadius(this, auxSolidIcosahedron, nullptr), kRadius, 1.5 / kPixelsPerUnit);
}

TEST_F(PlatonicTest, OctahedronHasItsCircumradius) {
  EXPECT_NEAR(DrawnRadius(this, auxSolidOctahedron, nullptr), kRadius, 1.5 / kPixelsPerUnit);
  // Seen along an axis it is a square standing on a corner: the centre row is widest.
  EXPECT_TRUE(LitAt(kRadius - 0.1, 0.01));
  EXPECT_FALSE(LitAt(kRadius - 0.1, 0.3));
}

TEST_F(PlatonicTest, TetrahedronHasItsCircumradius) {
  EXPECT_NEAR(DrawnRadius(this, auxSolidTetrahedron, TetrahedronVertexOntoX), kRadius,
              1.5 / kPixelsPerUnit);
}

TEST_F(PlatonicTest, DodecahedronIsDrawnAtRadiusOver173) {
  // Its vertices lie at sqrt(3) before the 1/1.73 scale.
  EXPECT_NEAR(DrawnRadius(this, auxSolidDodecahedron, nullptr), kRadius * std::sqrt(3.0) / 1.73,
              1.5 / kPixelsPerUnit);
}

TEST_F(PlatonicTest, WireSolidsHaveTheSameExtentButAreNotFilled) {
  void (*solid[])(GLdouble) = {auxSolidIcosahedron, auxSolidOctahedron, auxSolidDodecahedron};
  void (*wire[])(GLdouble) = {auxWireIcosahedron, auxWireOctahedron, auxWireDodecahedron};
  for (int i = 0; i < 3; i++) {
    Clear();
    solid[i](kRadius);
    const int filled = LitCount();
    const double r = MaxLitRadius();
    Clear();
    wire[i](kRadius);
    EXPECT_LT(LitCount(), filled / 2) << "shape " << i;
    EXPECT_NEAR(MaxLitRadius(), r, 1.5) << "shape " << i;
  }
}

TEST_F(PlatonicTest, SolidFacesWindCounterClockwiseFromOutside) {
  void (*solid[])(GLdouble) = {auxSolidIcosahedron, auxSolidOctahedron, auxSolidTetrahedron,
                               auxSolidDodecahedron};
  for (auto* shape : solid) {
    Clear();
    shape(kRadius);
    const int all = LitCount();
    Clear();
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);  // only faces turned away from the eye remain, hidden by nothing
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glClearDepth(0);
    glClear(GL_DEPTH_BUFFER_BIT);
    shape(kRadius);
    // With front faces culled we still see the back half; the silhouette stays the same.
    EXPECT_NEAR(LitCount(), all, all * 0.02);
    glDisable(GL_DEPTH_TEST);
    glClearDepth(1);
    Clear();
    glCullFace(GL_BACK);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);  // default light shines along -z from the eye
    shape(kRadius);
    // Outward normals on the visible faces catch the light.
    EXPECT_GT(LitCount(), all * 0.9);
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
  }
}

}  // namespace
