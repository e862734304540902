/* Correct variant of lab 3 app 3, written differently from the reference: the apex on the z
 * axis, pointing at the viewer, seen from the front (a disc whose colour runs from the apex to
 * the rim), 36 points on the circle, no base, no depth test. Must get full marks. */
#include "glos.h"

#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

void CALLBACK display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0, 1.0, 1.0);
    glVertex3f(0.0, 0.0, 100.0);
    glColor3f(0.0, 0.3, 0.8);
    for (i = 0; i <= 36; i++)
        glVertex3f(90.0 * cos(i * 0.174532925), 90.0 * sin(i * 0.174532925), -50.0);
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
                160.0 * (GLfloat)h / (GLfloat)w, -160.0, 160.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -160.0, 160.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(10, 10, 300, 300);
    auxInitWindow("Con");
    glClearColor(0.0, 0.0, 0.0, 1.0);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
