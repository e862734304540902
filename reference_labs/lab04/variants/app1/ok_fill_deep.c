/* Correct variant of lab 4 app 1, written differently from the reference: GLU_FILL (a flat
 * grey disc, as there is no lighting yet), gluSphere(q, 120, 40, 40), z from -500 to 500, no
 * rotation, the quadric created in main, another window size. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLUquadricObj *sfera;

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glColor3f(0.5, 0.5, 0.5);
    gluSphere(sfera, 120.0, 40, 40);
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
                160.0 * (GLfloat)h / (GLfloat)w, -500.0, 500.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -500.0, 500.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 500, 400);
    auxInitWindow("Sfera GLU");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    sfera = gluNewQuadric();
    gluQuadricDrawStyle(sfera, GLU_FILL);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
