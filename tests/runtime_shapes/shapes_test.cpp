// Quadric shapes, boxes and tori: where they are, how big, and that their display lists are
// built once and shared the way the original shares them.
#include <GL/glaux.h>

#include <cmath>

#include "gl_fixture.h"

namespace {

class ShapesTest : public GlTest {};

// Half the lit width of the row through the image centre, in pixels.
double HalfWidthAtCentreRow(GlTest* t, int y) {
  int x0 = -1, x1 = -1;
  for (int x = 0; x < GlTest::kSize; x++)
    if (t->Lit(x, y)) {
      if (x0 < 0) x0 = x;
      x1 = x;
    }
  return x0 < 0 ? 0 : (x1 - x0 + 1) / 2.0;
}

TEST_F(ShapesTest, SolidSphereCoversCentreNotCornersWithItsRadius) {
  auxSolidSphere(1.0);
  EXPECT_TRUE(Lit(64, 64));
  EXPECT_FALSE(Lit(2, 2));
  EXPECT_FALSE(Lit(125, 125));
  EXPECT_NEAR(HalfWidthAtCentreRow(this, 64), 1.0 * kPixelsPerUnit, 1.0);
  EXPECT_NEAR(LitBounds().height() / 2.0, 1.0 * kPixelsPerUnit, 1.0);
  Clear();
  auxSolidSphere(1.5);
  EXPECT_NEAR(HalfWidthAtCentreRow(this, 64), 1.5 * kPixelsPerUnit, 1.0);
}

TEST_F(ShapesTest, WireSphereIsLinesNotAFilledDisc) {
  auxSolidSphere(1.0);
  const int solid = LitCount();
  Clear();
  auxWireSphere(1.0);
  const int wire = LitCount();
  EXPECT_GT(wire, 100);
  EXPECT_LT(wire, solid * 0.6);
  EXPECT_NEAR(LitBounds().width() / 2.0, 1.0 * kPixelsPerUnit, 1.0);
}

TEST_F(ShapesTest, CylinderHangsDownFromYPlusOne) {
  auxSolidCylinder(0.5, 1.5);  // occupies y in [-0.5, 1]
  EXPECT_TRUE(LitAt(0, 0.9));
  EXPECT_TRUE(LitAt(0, -0.4));
  EXPECT_TRUE(LitAt(0.45, 0.2));
  EXPECT_FALSE(LitAt(0, 1.1));
  EXPECT_FALSE(LitAt(0, -0.6));
  EXPECT_FALSE(LitAt(0.6, 0.2));
  const PixelBox b = LitBounds();
  EXPECT_NEAR(b.y1 + 1, (1.0 + 2) * kPixelsPerUnit, 1.0);
  EXPECT_NEAR(b.y0, (-0.5 + 2) * kPixelsPerUnit, 1.0);
}

TEST_F(ShapesTest, ConePointsAlongPlusZWithoutABase) {
  glRotatef(-90, 1, 0, 0);  // world +z is now screen +y
  auxSolidCone(0.5, 1.5);
  EXPECT_TRUE(LitAt(0.4, 0.05));  // wide at the base, z = 0
  EXPECT_TRUE(LitAt(0, 1.3));     // narrow near the apex, z = 1.5
  EXPECT_FALSE(LitAt(0.3, 1.3));
  EXPECT_FALSE(LitAt(0, -0.1));  // nothing below the base
  EXPECT_FALSE(LitAt(0, 1.6));   // nor beyond the apex
  // Seen from below with back faces culled, an open cone shows nothing: there is no disc.
  Clear();
  glEnable(GL_CULL_FACE);
  glRotatef(180, 1, 0, 0);
  auxSolidCone(0.5, 1.5);
  EXPECT_EQ(LitCount(), 0);
  Clear();
  auxSolidCone(0.5, 1.5);  // from above, the outside faces the eye
  EXPECT_GT(LitCount(), 500);
}

TEST_F(ShapesTest, CubeAndBoxAreCentredAndSized) {
  auxSolidCube(1.0);
  PixelBox b = LitBounds();
  EXPECT_NEAR(b.width(), 1.0 * kPixelsPerUnit, 1.0);
  EXPECT_NEAR(b.height(), 1.0 * kPixelsPerUnit, 1.0);
  EXPECT_NEAR((b.x0 + b.x1 + 1) / 2.0, 64, 1.0);
  Clear();
  auxSolidBox(2.0, 1.0, 0.5);
  b = LitBounds();
  EXPECT_NEAR(b.width(), 2.0 * kPixelsPerUnit, 1.0);
  EXPECT_NEAR(b.height(), 1.0 * kPixelsPerUnit, 1.0);
  Clear();
  glRotatef(90, 1, 0, 0);  // depth now shows as height
  auxSolidBox(2.0, 1.0, 0.5);
  EXPECT_NEAR(LitBounds().height(), 0.5 * kPixelsPerUnit, 1.0);
}

TEST_F(ShapesTest, WireCubeIsAnOutline) {
  auxWireCube(2.0);
  EXPECT_FALSE(Lit(64, 64));
  EXPECT_NEAR(LitBounds().width(), 2.0 * kPixelsPerUnit, 1.5);
}

TEST_F(ShapesTest, SolidTorusIsARingAroundZ) {
  auxSolidTorus(0.25, 1.0);  // tube radius 0.25 at distance 1 from the axis
  EXPECT_FALSE(Lit(64, 64));
  EXPECT_TRUE(LitAt(1.0, 0.01));
  EXPECT_TRUE(LitAt(0.01, -1.0));
  EXPECT_FALSE(LitAt(0.6, 0.01));
  EXPECT_NEAR(LitBounds().width() / 2.0, 1.25 * kPixelsPerUnit, 1.0);
}

// Display lists that exist among the first names GL hands out.
int CountLists() {
  int n = 0;
  for (GLuint i = 1; i < 200; i++) n += glIsList(i) ? 1 : 0;
  return n;
}

TEST_F(ShapesTest, ShapeListIsBuiltOnceAndReplayed) {
  ASSERT_EQ(CountLists(), 0);
  auxSolidSphere(1.0);
  EXPECT_EQ(CountLists(), 1);
  const auto first = Snapshot();
  Clear();
  auxSolidSphere(1.0);
  EXPECT_EQ(Snapshot(), first);
  EXPECT_EQ(CountLists(), 1) << "the second draw compiled a new list";
  auxSolidSphere(0.5);  // other parameters: a list of its own
  EXPECT_EQ(CountLists(), 2);
  auxWireSphere(0.5);  // and wire is not solid
  EXPECT_EQ(CountLists(), 3);
}

// Lit and turned as the Red Book's scene.c draws its torus.
void LightLikeScene() {
  const GLfloat position[] = {1.0f, 1.0f, 1.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
}

TEST_F(ShapesTest, FirstDrawIsExecutedWhileItsListIsCompiledAsTheOriginalDid) {
  // The reference: the same torus executed straight away, inside a list of the program's that
  // is compiled and executed (the shape then emits its geometry into it, no list of its own).
  LightLikeScene();
  const GLuint mine = glGenLists(1);
  glNewList(mine, GL_COMPILE_AND_EXECUTE);
  auxSolidTorus(0.275, 0.85);
  glEndList();
  const auto executed = Snapshot();
  ASSERT_GT(LitCount(), 1000);
  Clear();
  LightLikeScene();
  auxSolidTorus(0.275, 0.85);  // the first draw through the shape's own list
  const auto first = Snapshot();
  ASSERT_EQ(first.size(), executed.size());
  int differing = 0;
  for (size_t i = 0; i < first.size(); i += 4)
    differing += first[i] != executed[i] || first[i + 1] != executed[i + 1] ||
                 first[i + 2] != executed[i + 2];
  EXPECT_EQ(differing, 0) << "pixels of the first frame differ from the executed list: a replay";
}

TEST_F(ShapesTest, ShapeIsRebuiltWhenTheProgramDeletedItsList) {
  auxSolidSphere(1.0);
  glDeleteLists(1, 100);
  Clear();
  auxSolidSphere(1.0);
  EXPECT_TRUE(Lit(64, 64));
}

TEST_F(ShapesTest, ProgramListNamesAreNotTaken) {
  const GLuint mine = glGenLists(1);
  glNewList(mine, GL_COMPILE);
  glEndList();
  auxSolidCube(1.0);
  auxWireTorus(0.2, 1.0);
  const GLuint next = glGenLists(1);
  EXPECT_EQ(next, mine + 3);
}

TEST_F(ShapesTest, SolidCylinderReplaysTheWireOneOfTheSameSize) {
  auxWireCylinder(0.5, 1.0);
  const int wire = LitCount();
  Clear();
  auxSolidCylinder(0.5, 1.0);
  EXPECT_EQ(LitCount(), wire) << "solid cylinder must share the wire cylinder's list";
  Clear();
  auxSolidCylinder(0.5, 1.25);  // a size not drawn wire before is solid
  EXPECT_GT(LitCount(), wire * 1.5);
}

TEST_F(ShapesTest, SolidConeReplaysTheWireOneOfTheSameSize) {
  auxWireCone(0.8, 1.0);
  const int wire = LitCount();
  Clear();
  auxSolidCone(0.8, 1.0);
  EXPECT_EQ(LitCount(), wire);
  Clear();
  auxSolidCone(0.8, 1.1);
  EXPECT_GT(LitCount(), wire * 1.5);
}

TEST_F(ShapesTest, ShapeInsideProgramListIsRecordedThere) {
  const GLuint mine = glGenLists(1);
  glNewList(mine, GL_COMPILE);
  auxSolidSphere(1.0);
  glEndList();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(LitCount(), 0);  // GL_COMPILE draws nothing yet
  glCallList(mine);
  EXPECT_TRUE(Lit(64, 64));
  Clear();
  auxSolidSphere(1.0);  // and outside a list the shape still draws
  EXPECT_TRUE(Lit(64, 64));
}

TEST_F(ShapesTest, ShapesLeaveMatrixAndAttribStacksBalanced) {
  GLint depth_before = 0, attrib_before = 0;
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth_before);
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &attrib_before);
  GLfloat before[16], after[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, before);
  auxSolidCylinder(0.5, 1.0);
  auxWireDodecahedron(1.0);
  auxSolidTeapot(1.0);
  glGetFloatv(GL_MODELVIEW_MATRIX, after);
  for (int i = 0; i < 16; i++) EXPECT_FLOAT_EQ(after[i], before[i]);
  GLint depth_after = 0, attrib_after = 0;
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth_after);
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &attrib_after);
  EXPECT_EQ(depth_after, depth_before);
  EXPECT_EQ(attrib_after, attrib_before);
  EXPECT_FALSE(glIsEnabled(GL_MAP2_VERTEX_3));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(ShapesTest, AuxColourTableHasTheNamedColours) {
  const float expect[][4] = {{AUX_BLACK, 0, 0, 0},  {AUX_RED, 1, 0, 0},  {AUX_GREEN, 0, 1, 0},
                             {AUX_YELLOW, 1, 1, 0}, {AUX_BLUE, 0, 0, 1}, {AUX_MAGENTA, 1, 0, 1},
                             {AUX_CYAN, 0, 1, 1},   {AUX_WHITE, 1, 1, 1}};
  for (const auto& e : expect)
    for (int c = 0; c < 3; c++) EXPECT_FLOAT_EQ(auxRGBMap[static_cast<int>(e[0])][c], e[c + 1]);
  EXPECT_EQ(auxGetColorMapSize(), 0);
  AUX_SETCOLOR(AUX_RGB, AUX_RED);
  GLfloat colour[4];
  glGetFloatv(GL_CURRENT_COLOR, colour);
  EXPECT_FLOAT_EQ(colour[0], 1);
  EXPECT_FLOAT_EQ(colour[1], 0);
}

}  // namespace
