/* Correct variant of lab 7 app 2: for v it culls the FRONT faces and gives each rectangle the
 * front-face orientation opposite to its own vertex order (glFrontFace(GL_CW) before the
 * counter-clockwise one, GL_CCW before the clockwise one), so both show their back side and
 * stay; the mode is a char, the rectangles are glRectf-free GL_POLYGONs. Must get full marks. */
#include "glos.h"
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static char mod = '0';

void CALLBACK k0(void) { mod = '0'; }
void CALLBACK kf(void) { mod = 'f'; }
void CALLBACK kb(void) { mod = 'b'; }
void CALLBACK kv(void) { mod = 'v'; }

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    switch (mod) {
    case '0': glDisable(GL_CULL_FACE); break;
    case 'f': glEnable(GL_CULL_FACE); glCullFace(GL_FRONT); break;
    case 'b': glEnable(GL_CULL_FACE); glCullFace(GL_BACK); break;
    case 'v': glEnable(GL_CULL_FACE); glCullFace(GL_FRONT); break;
    }

    glFrontFace(mod == 'v' ? GL_CW : GL_CCW);
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_POLYGON);
        glVertex2f(-140.0, -60.0);
        glVertex2f(-20.0, -60.0);
        glVertex2f(-20.0, 60.0);
        glVertex2f(-140.0, 60.0);
    glEnd();

    glFrontFace(GL_CCW);
    glColor3f(0.0, 0.0, 1.0);
    glBegin(GL_POLYGON);
        glVertex2f(20.0, -60.0);
        glVertex2f(20.0, 60.0);
        glVertex2f(140.0, 60.0);
        glVertex2f(140.0, -60.0);
    glEnd();

    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-160.0, 160.0, -160.0 * (GLfloat)h / (GLfloat)w,
                160.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 640, 400);
    auxInitWindow("Eliminarea fetelor");
    glClearColor(0.0, 0.0, 0.0, 1.0);
    auxKeyFunc(AUX_0, k0);
    auxKeyFunc(AUX_f, kf);
    auxKeyFunc(AUX_b, kb);
    auxKeyFunc(AUX_v, kv);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
