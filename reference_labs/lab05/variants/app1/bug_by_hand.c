/* Buggy variant of lab 5 app 1: the two Bezier segments are computed by hand with the Bernstein
 * polynomials and glVertex, without OpenGL's evaluators. Must lose two_segments and
 * evaluators. */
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
    {  0.0, 0.0, 0.0}, {  1.0, -3.0, 0.0},
    {  3.0, -3.0, 0.0}, {  4.0, 0.0, 0.0}};

static void bezier(GLfloat p[4][3])
{
    int i, k;
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 30; i++) {
        GLfloat u = (GLfloat) i / 30.0f, v = 1.0f - u, b[4], x = 0, y = 0;
        b[0] = v * v * v; b[1] = 3 * u * v * v; b[2] = 3 * u * u * v; b[3] = u * u * u;
        for (k = 0; k < 4; k++) { x += b[k] * p[k][0]; y += b[k] * p[k][1]; }
        glVertex2f(x, y);
    }
    glEnd();
}

void myinit(void)
{
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glShadeModel(GL_FLAT);
}

void CALLBACK display(void)
{
    int i;

    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 1.0, 1.0);
    /* setarile evaluatorului se fac inaintea fiecarui segment */
    bezier(seg1);
    glColor3f(0.0, 1.0, 1.0);
    bezier(seg2);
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
