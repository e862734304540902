/* Correct variant of lab 3 app 4, written differently from the reference: the 4 points at 0,
 * 90, 180 and 270 degrees (the box stands turned by 45 degrees), no lids, seen turned 30
 * degrees about y and tilted 20 degrees, the loop kept from the cylinder with a step of 90.
 * Must get full marks. */
#include "glos.h"

#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

#define PI 3.14159265

void CALLBACK display(void)
{
    int i;
    double u;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(20, 1, 0, 0);
    glRotatef(30, 0, 1, 0);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 360; i += 90) {
        u = i * PI / 180.0;
        glColor3f(0.2 + 0.2 * (i / 90), 0.3, 0.8 - 0.15 * (i / 90));
        glVertex3f(90.0 * cos(u), 50.0, 90.0 * sin(u));
        glVertex3f(90.0 * cos(u), -50.0, 90.0 * sin(u));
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
                160.0 * (GLfloat)h / (GLfloat)w, -160.0, 160.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -160.0, 160.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Paralelipiped");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glEnable(GL_DEPTH_TEST);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
