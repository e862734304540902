/* Correct variant of lab 5 app 1: the wave the other way up (first hump below, as sin x on
 * [-pi, pi]), the seven control points in one array whose two segments share P (glMap1f from
 * element 0 and from element 3), big control points, a grey control polygon. Must get full
 * marks. */
#include "glos.h"
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLfloat puncte[7][3] = {
    {-4.0, 0.0, 0.0}, {-3.0, -3.0, 0.0}, {-1.0, -3.0, 0.0}, {0.0, 0.0, 0.0},
    {1.0, 3.0, 0.0}, {3.0, 3.0, 0.0}, {4.0, 0.0, 0.0}};

void deseneazaSegment(int primul)
{
    int i;
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &puncte[primul][0]);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 50; i++)
        glEvalCoord1f((GLfloat) i / 50.0f);
    glEnd();
}

void CALLBACK display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.5, 0.5, 0.5);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 7; i++) glVertex3fv(puncte[i]);
    glEnd();
    glColor3f(1.0, 1.0, 1.0);
    deseneazaSegment(0);
    deseneazaSegment(3);
    glPointSize(8.0);
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_POINTS);
    for (i = 0; i < 7; i++) glVertex3fv(puncte[i]);
    glEnd();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-5.0, 5.0, -5.0 * (GLfloat) h / (GLfloat) w, 5.0 * (GLfloat) h / (GLfloat) w, -5.0, 5.0);
    else
        glOrtho(-5.0 * (GLfloat) w / (GLfloat) h, 5.0 * (GLfloat) w / (GLfloat) h, -5.0, 5.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 600, 600);
    auxInitWindow("Sinusoida din doua segmente");
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glEnable(GL_MAP1_VERTEX_3);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
