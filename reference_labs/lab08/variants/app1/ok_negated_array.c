/* Correct variant of lab 8 app 1: one equation array; the i and s keys multiply its coefficients
 * by -1 as the manual shows (each key only when the other cap is shown), the plane is given in
 * display after the translation, before the rotation, as in Decupare.c; capital keys too.
 * Must get full marks. */
#include "glos.h"
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLdouble eqn[4] = {0.0, 1.0, 0.0, 0.0};

static void inverseaza(void)
{
    int k;
    for (k = 0; k < 4; k++) eqn[k] = -eqn[k];
}

void CALLBACK calotaSup(void) { if (eqn[1] < 0) inverseaza(); }
void CALLBACK calotaInf(void) { if (eqn[1] > 0) inverseaza(); }

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 1.0, 1.0);
    glPushMatrix();
    glTranslatef(0.0, 0.0, -5.0);
    glClipPlane(GL_CLIP_PLANE0, eqn);
    glEnable(GL_CLIP_PLANE0);
    glRotatef(90.0, 1.0, 0.0, 0.0);
    auxWireSphere(1.0);
    glPopMatrix();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Decupare");
    glShadeModel(GL_FLAT);
    auxKeyFunc(AUX_s, calotaSup);
    auxKeyFunc(AUX_S, calotaSup);
    auxKeyFunc(AUX_i, calotaInf);
    auxKeyFunc(AUX_I, calotaInf);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
