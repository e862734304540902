/* Buggy variant of lab 5 app 2: the knot vector of Curba_spline.c (10 values, for 6 control
 * points) is kept for the 10 points of the e: GLU takes knots - order = 6 control points, and
 * the curve stops before the bowl is closed: no back on the left. Must lose back. */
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

GLfloat knots[10] = {0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0};

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
    theNurb = gluNewNurbsRenderer();
    gluNurbsProperty(theNurb, GLU_SAMPLING_TOLERANCE, 10.0);
}

void CALLBACK display(void)
{
    int i;

    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(2.0);
    glColor3f(0.0, 0.0, 1.0);
    gluBeginCurve(theNurb);
        /* noduri, vectorul nodurilor, distanta intre doua puncte de control,
           punctele de control, ordinul curbei, tipul evaluatorului */
        gluNurbsCurve(theNurb, 10, knots, 3, &ctlpoints[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(theNurb);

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
