/* Correct variant of lab 3 app 2, written differently from the reference: the cylinder is seen
 * straight from the front (no rotation, so it shows as a shaded rectangle), no depth test,
 * 36 rectangles, glVertex3d, radius 100 and height 200, z from -150 to 150, grey shades.
 * Must get full marks. */
#include "glos.h"

#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

#define PI 3.14159265358979

void CALLBACK display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 36; i++) {
        double u = i * 10 * PI / 180.0;
        double g = 0.3 + 0.3 * (1 + sin(u));
        glColor3d(g, g, g);
        glVertex3d(100 * cos(u), 100, 100 * sin(u));
        glVertex3d(100 * cos(u), -100, 100 * sin(u));
    }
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
                160.0 * (GLfloat)h / (GLfloat)w, -150.0, 150.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -150.0, 150.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 400, 400);
    auxInitWindow("Cilindru");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
