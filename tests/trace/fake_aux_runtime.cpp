// Test-only stand-in for the aux runtime (harness/runtime), which this test binary does not
// link: each function records that it was reached, and with what, so the tests can see the
// wrappers forward. Including glaux.h makes the compiler check every signature.
#include "fake_aux_runtime.h"

#include <GL/glaux.h>

namespace glgrade::trace::testing {
std::string g_aux_last;
double g_aux_arg = 0;
AUX_RGBImageRec g_aux_image = {2, 3, nullptr};
}  // namespace glgrade::trace::testing

using glgrade::trace::testing::g_aux_arg;
using glgrade::trace::testing::g_aux_image;
using glgrade::trace::testing::g_aux_last;

#define REACHED() g_aux_last = __func__

extern "C" {
float auxRGBMap[20][3];

void APIENTRY auxInitDisplayMode(GLenum mode) {
  REACHED(), g_aux_arg = mode;
}
void APIENTRY auxInitPosition(int, int, int, int) {
  REACHED();
}
GLenum APIENTRY auxInitWindowA(LPCSTR) {
  return REACHED(), 1;
}
GLenum APIENTRY auxInitWindowW(LPCWSTR) {
  return REACHED(), 1;
}
void APIENTRY auxCloseWindow(void) {
  REACHED();
}
void APIENTRY auxQuit(void) {
  REACHED();
}
void APIENTRY auxSwapBuffers(void) {
  REACHED();
}
void APIENTRY auxMainLoop(AUXMAINPROC) {
  REACHED();
}
void APIENTRY auxExposeFunc(AUXEXPOSEPROC) {
  REACHED();
}
void APIENTRY auxReshapeFunc(AUXRESHAPEPROC) {
  REACHED();
}
void APIENTRY auxIdleFunc(AUXIDLEPROC) {
  REACHED();
}
void APIENTRY auxKeyFunc(int, AUXKEYPROC) {
  REACHED();
}
void APIENTRY auxMouseFunc(int, int, AUXMOUSEPROC) {
  REACHED();
}
void APIENTRY auxGetMouseLoc(int*, int*) {
  REACHED();
}
HWND APIENTRY auxGetHWND(void) {
  return REACHED(), nullptr;
}
HDC APIENTRY auxGetHDC(void) {
  return REACHED(), nullptr;
}
HGLRC APIENTRY auxGetHGLRC(void) {
  return REACHED(), nullptr;
}
GLenum APIENTRY auxInitDisplayModePolicy(GLenum) {
  return REACHED(), 0;
}
GLenum APIENTRY auxInitDisplayModeID(GLint) {
  return REACHED(), 0;
}
GLenum APIENTRY auxGetDisplayModePolicy(void) {
  return REACHED(), 0;
}
GLint APIENTRY auxGetDisplayModeID(void) {
  return REACHED(), 0;
}
GLenum APIENTRY auxGetDisplayMode(void) {
  return REACHED(), 0;
}
int APIENTRY auxGetColorMapSize(void) {
  return REACHED(), 0;
}
void APIENTRY auxSetOneColor(int, float, float, float) {
  REACHED();
}
void APIENTRY auxSetFogRamp(int, int) {
  REACHED();
}
void APIENTRY auxSetGreyRamp(void) {
  REACHED();
}
void APIENTRY auxSetRGBMap(int, float*) {
  REACHED();
}
AUX_RGBImageRec* APIENTRY auxRGBImageLoadA(LPCSTR) {
  return REACHED(), &g_aux_image;
}
AUX_RGBImageRec* APIENTRY auxRGBImageLoadW(LPCWSTR) {
  return REACHED(), &g_aux_image;
}
AUX_RGBImageRec* APIENTRY auxDIBImageLoadA(LPCSTR) {
  return REACHED(), &g_aux_image;
}
AUX_RGBImageRec* APIENTRY auxDIBImageLoadW(LPCWSTR) {
  return REACHED(), &g_aux_image;
}
void APIENTRY auxCreateFont(void) {
  REACHED();
}
void APIENTRY auxDrawStrA(LPCSTR) {
  REACHED();
}
void APIENTRY auxDrawStrW(LPCWSTR) {
  REACHED();
}
void APIENTRY auxWireSphere(GLdouble r) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxSolidSphere(GLdouble r) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxWireCube(GLdouble s) {
  REACHED(), g_aux_arg = s;
}
void APIENTRY auxSolidCube(GLdouble s) {
  REACHED(), g_aux_arg = s;
}
void APIENTRY auxWireBox(GLdouble w, GLdouble, GLdouble) {
  REACHED(), g_aux_arg = w;
}
void APIENTRY auxSolidBox(GLdouble w, GLdouble, GLdouble) {
  REACHED(), g_aux_arg = w;
}
void APIENTRY auxWireTorus(GLdouble, GLdouble o) {
  REACHED(), g_aux_arg = o;
}
void APIENTRY auxSolidTorus(GLdouble, GLdouble o) {
  REACHED(), g_aux_arg = o;
}
void APIENTRY auxWireCylinder(GLdouble r, GLdouble) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxSolidCylinder(GLdouble r, GLdouble) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxWireIcosahedron(GLdouble r) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxSolidIcosahedron(GLdouble r) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxWireOctahedron(GLdouble r) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxSolidOctahedron(GLdouble r) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxWireTetrahedron(GLdouble r) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxSolidTetrahedron(GLdouble r) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxWireDodecahedron(GLdouble r) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxSolidDodecahedron(GLdouble r) {
  REACHED(), g_aux_arg = r;
}
void APIENTRY auxWireCone(GLdouble b, GLdouble) {
  REACHED(), g_aux_arg = b;
}
void APIENTRY auxSolidCone(GLdouble b, GLdouble) {
  REACHED(), g_aux_arg = b;
}
void APIENTRY auxWireTeapot(GLdouble s) {
  REACHED(), g_aux_arg = s;
}
void APIENTRY auxSolidTeapot(GLdouble s) {
  REACHED(), g_aux_arg = s;
}
}
