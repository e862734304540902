// A small lab-like OpenGL program (OSMesa/llvmpipe + GLU): a lit, rotating sphere and teapot-sized
// workload, rendered for a few frames, read back and hashed, so that a box that breaks llvmpipe
// (threads, JIT, address space) shows up as a different or missing hash.
#pragma once

inline constexpr const char* kGlProgram = R"(
#include <GL/osmesa.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
int main(int argc, char** argv) {
  int w = 320, h = 240, frames = argc > 1 ? atoi(argv[1]) : 10;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  unsigned char* buf = malloc(w * h * 4);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) { puts("no context"); return 2; }
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(45, (double)w / h, 1, 100);
  glMatrixMode(GL_MODELVIEW);
  GLUquadric* q = gluNewQuadric();
  unsigned long hash = 5381;
  for (int f = 0; f < frames; ++f) {
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
    glRotatef(f * 10.0f, 0.3f, 1, 0);
    gluSphere(q, 1.2, 64, 48);
    glTranslatef(1.5f, 0, 0);
    gluCylinder(q, 0.3, 0.1, 1.5, 32, 8);
    glFinish();
  }
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  for (int i = 0; i < w * h * 4; ++i) hash = hash * 33 + buf[i];
  printf("%016lx\n", hash);
  return 0;
}
)";
