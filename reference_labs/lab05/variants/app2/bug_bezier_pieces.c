/* Buggy variant of lab 5 app 2: the e is drawn with two Bezier evaluators (glMap1f) instead of a
 * B-spline through GLU. Must lose nurbs. */
/*
 * Laborator 5, Aplicatia 2: litera "e" dintr-o curba B-spline cubica.
 * grad 3 => t = 4; n = 9 => 10 puncte de control; u in [0, 7];
 * n + t + 1 = 14 valori nodale: 0 0 0 0 1 2 3 4 5 6 7 7 7 7
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLUnurbsObj *theNurb;

GLfloat ctlpoints[10][3] = {
    {-2.5, 0.0, 0.0}, { 0.0, 0.0, 0.0}, { 2.5, 0.0, 0.0},
    { 2.5, 2.5, 0.0}, { 0.0, 3.2, 0.0}, {-2.8, 2.5, 0.0},
    {-3.0, -1.0, 0.0}, {-1.5, -3.2, 0.0}, { 1.5, -3.2, 0.0},
    { 2.8, -1.8, 0.0}};

GLfloat knots[14] = {0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0,
                     7.0, 7.0, 7.0, 7.0};

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glEnable(GL_MAP1_VERTEX_3);
}

void CALLBACK display(void)
{
    int i;

    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(2.0);
    glColor3f(0.0, 0.0, 1.0);
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &ctlpoints[0][0]);
    glBegin(GL_LINE_STRIP);
        for (i = 0; i <= 30; i++) glEvalCoord1f((GLfloat) i / 30.0);
    glEnd();
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &ctlpoints[3][0]);
    glBegin(GL_LINE_STRIP);
        for (i = 0; i <= 30; i++) glEvalCoord1f((GLfloat) i / 30.0);
    glEnd();
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &ctlpoints[6][0]);
    glBegin(GL_LINE_STRIP);
        for (i = 0; i <= 30; i++) glEvalCoord1f((GLfloat) i / 30.0);
    glEnd();

    glPointSize(5.0);
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_POINTS);
        for (i = 0; i < 10; i++)
            glVertex3fv(&ctlpoints[i][0]);
    glEnd();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-5.0, 5.0, -5.0 * (GLfloat) h / (GLfloat) w,
                5.0 * (GLfloat) h / (GLfloat) w, -5.0, 5.0);
    else
        glOrtho(-5.0 * (GLfloat) w / (GLfloat) h,
                5.0 * (GLfloat) w / (GLfloat) h, -5.0, 5.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Litera e");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
