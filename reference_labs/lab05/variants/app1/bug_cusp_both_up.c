/* Buggy variant of lab 5 app 1: the second segment's inner control points are above the axis
 * too: the tangents at P are not collinear (no G1 continuity), the curve has a cusp at P and
 * both humps are above the axis, an "m" and not a sine. Must lose wave_below. */
/*
 * Laborator 5, Aplicatia 1: o sinusoida din doua segmente Bezier cubice.
 * In punctul comun P = (0, 0) tangentele sunt coliniare (P2, P, P4 pe aceeasi
 * dreapta): continuitate geometrica de ordinul 1.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLfloat seg1[4][3] = {
    { -4.0, 0.0, 0.0}, { -3.0, 3.0, 0.0},
    { -1.0, 3.0, 0.0}, {  0.0, 0.0, 0.0}};
GLfloat seg2[4][3] = {
    {  0.0, 0.0, 0.0}, {  1.0, 3.0, 0.0},
    {  3.0, 3.0, 0.0}, {  4.0, 0.0, 0.0}};

void myinit(void)
{
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glEnable(GL_MAP1_VERTEX_3);
    glShadeModel(GL_FLAT);
}

void CALLBACK display(void)
{
    int i;

    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 1.0, 1.0);
    /* setarile evaluatorului se fac inaintea fiecarui segment */
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &seg1[0][0]);
    glBegin(GL_LINE_STRIP);
        for (i = 0; i <= 30; i++)
            glEvalCoord1f((GLfloat) i / 30.0);
    glEnd();
    glColor3f(0.0, 1.0, 1.0);
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &seg2[0][0]);
    glBegin(GL_LINE_STRIP);
        for (i = 0; i <= 30; i++)
            glEvalCoord1f((GLfloat) i / 30.0);
    glEnd();
    /* tangenta comuna in P */
    glColor3f(0.5, 0.5, 0.5);
    glBegin(GL_LINES);
        glVertex3fv(&seg1[2][0]);
        glVertex3fv(&seg2[1][0]);
    glEnd();
    glPointSize(5.0);
    glColor3f(1.0, 1.0, 0.0);
    glBegin(GL_POINTS);
        for (i = 0; i < 4; i++) {
            glVertex3fv(&seg1[i][0]);
            glVertex3fv(&seg2[i][0]);
        }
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
    auxInitWindow("Sinusoida");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
