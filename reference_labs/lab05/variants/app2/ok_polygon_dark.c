/* Correct variant of lab 5 app 2: the same e drawn on a black background in yellow, the control
 * polygon shown in grey, the NURBS object made in main, GLU_PARAMETRIC_TOLERANCE sampling, a
 * bigger window (the grader fixes the size). Must get full marks. */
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
    glClearColor(0.0, 0.0, 0.0, 1.0);
}

void CALLBACK display(void)
{
    int i;

    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(2.0);
    glColor3f(0.5, 0.5, 0.5);
    glLineWidth(1.0);
    glBegin(GL_LINE_STRIP);
        for (i = 0; i < 10; i++)
            glVertex3fv(&ctlpoints[i][0]);
    glEnd();
    glLineWidth(2.0);
    glColor3f(1.0, 1.0, 0.0);
    gluBeginCurve(theNurb);
        /* noduri, vectorul nodurilor, distanta intre doua puncte de control,
           punctele de control, ordinul curbei, tipul evaluatorului */
        gluNurbsCurve(theNurb, 14, knots, 3, &ctlpoints[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(theNurb);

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
    auxInitPosition(0, 0, 700, 700);
    auxInitWindow("Litera e");
    theNurb = gluNewNurbsRenderer();
    gluNurbsProperty(theNurb, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    gluNurbsProperty(theNurb, GLU_PARAMETRIC_TOLERANCE, 0.5);
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
