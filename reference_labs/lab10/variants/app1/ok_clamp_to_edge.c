/* Correct variant of lab 10 app 1, written differently from the reference: GL_CLAMP_TO_EDGE
 * instead of GL_CLAMP (the same picture with GL_NEAREST), the keys call glTexParameteri
 * themselves, the quads come from vertex and texture-coordinate tables and start at another
 * corner. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

#ifndef GL_CLAMP_TO_EDGE
#define GL_CLAMP_TO_EDGE 0x812F
#endif

GLubyte tabla[64][64][3];

static void wrap(GLint s, GLint t)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, s);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, t);
}

void CALLBACK tastaC(void) { wrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE); }
void CALLBACK tastaR(void) { wrap(GL_REPEAT, GL_REPEAT); }
void CALLBACK tastaS(void) { wrap(GL_REPEAT, GL_CLAMP_TO_EDGE); }

void myinit(void)
{
    int i, j;

    for (i = 0; i < 64; i++)
        for (j = 0; j < 64; j++) {
            GLubyte c = (((i & 8) == 0) ^ ((j & 8) == 0)) ? 255 : 0;
            tabla[i][j][0] = tabla[i][j][1] = tabla[i][j][2] = c;
        }
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, tabla);
    wrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glEnable(GL_TEXTURE_2D);
    glShadeModel(GL_FLAT);
}

void CALLBACK display(void)
{
    static const GLfloat v[8][3] = {
        { -2.0, 1.0, 0.0 }, { 0.0, 1.0, 0.0 }, { 0.0, -1.0, 0.0 }, { -2.0, -1.0, 0.0 },
        { 1.0, 1.0, 0.0 }, { 2.41421, 1.0, -1.41421 }, { 2.41421, -1.0, -1.41421 },
        { 1.0, -1.0, 0.0 } };
    static const GLfloat st[4][2] = { { 0.0, 3.0 }, { 3.0, 3.0 }, { 3.0, 0.0 }, { 0.0, 0.0 } };
    int i;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < 8; i++) {
        glTexCoord2fv(st[i % 4]);
        glVertex3fv(v[i]);
    }
    glEnd();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (h == 0) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat) w / (GLfloat) h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -3.6);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(10, 10, 400, 400);
    auxInitWindow("Wrap");
    myinit();
    auxKeyFunc(AUX_c, tastaC);
    auxKeyFunc(AUX_r, tastaR);
    auxKeyFunc(AUX_s, tastaS);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
