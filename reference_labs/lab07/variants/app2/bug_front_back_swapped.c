/* Buggy variant of lab 7 app 2: f and b are swapped: f culls the back faces, b the front ones.
 * Must lose cull_front, cull_back and cull_modes. */
/*
 * Laborator 7, Aplicatia 2: eliminarea fetelor cu glCullFace.
 * tasta 0: fara eliminare; f: se elimina fetele fata (GL_FRONT);
 * b: se elimina fetele spate (GL_BACK);
 * v: eliminare GL_BACK activa, dar ambele dreptunghiuri raman vizibile:
 *    orientarea directa se schimba cu glFrontFace(GL_CW) inainte de
 *    dreptunghiul dat in sensul acelor de ceasornic (modelarea nu se schimba).
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int mod = 0;

void CALLBACK FaraEliminare(void) { mod = 0; }
void CALLBACK EliminaFata(void) { mod = 1; }
void CALLBACK EliminaSpate(void) { mod = 2; }
void CALLBACK AmbeleVizibile(void) { mod = 3; }

void myinit(void)
{
    glClearColor(0.0, 0.0, 0.0, 1.0);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);

    if (mod == 0) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(mod == 2 ? GL_FRONT : GL_BACK);
    }
    glFrontFace(GL_CCW);

    /* sens trigonometric (GL_CCW) */
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
        glVertex2f(-140.0, -60.0);
        glVertex2f(-20.0, -60.0);
        glVertex2f(-20.0, 60.0);
        glVertex2f(-140.0, 60.0);
    glEnd();

    if (mod == 3)
        glFrontFace(GL_CW);
    /* sensul acelor de ceasornic (GL_CW) */
    glColor3f(0.0, 0.0, 1.0);
    glBegin(GL_QUADS);
        glVertex2f(20.0, -60.0);
        glVertex2f(20.0, 60.0);
        glVertex2f(140.0, 60.0);
        glVertex2f(140.0, -60.0);
    glEnd();
    glFrontFace(GL_CCW);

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

void main(void)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 400, 250);
    auxInitWindow("Eliminarea fetelor");
    myinit();
    auxKeyFunc(AUX_0, FaraEliminare);
    auxKeyFunc(AUX_f, EliminaFata);
    auxKeyFunc(AUX_b, EliminaSpate);
    auxKeyFunc(AUX_v, AmbeleVizibile);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
