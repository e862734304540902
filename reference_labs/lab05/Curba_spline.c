/*
 * Curba_spline.c
 * Programul afiseaza o curba B-spline cubica cu ajutorul bibliotecii GLU.
 * grad 3 => t = 4; n = 5 => 6 puncte de control; u in [0, 3];
 * n + t + 1 = 10 valori nodale: 0 0 0 0 1 2 3 3 3 3
 */
/* Reconstruction from the manual's description of lab 5 (see README). */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLUnurbsObj *theNurb;

GLfloat ctlpoints[6][3] = {
    {-4.0, -3.0, 0.0}, {-3.0, 3.0, 0.0}, {-1.0, -3.0, 0.0},
    { 1.0,  3.0, 0.0}, { 3.0, -3.0, 0.0}, { 4.0, 3.0, 0.0}};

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
        for (i = 0; i < 6; i++)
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
    auxInitWindow("Curba spline");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
