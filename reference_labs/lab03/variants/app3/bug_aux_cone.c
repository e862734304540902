/* Buggy variant of lab 3 app 3: the ready-made auxSolidCone instead of a GL_TRIANGLE_FAN of its
 * own. Must lose triangle_fan and enough_triangles. */
/*
 * Laborator 3, Aplicatia 3: con cu varful pe axa y (GL_TRIANGLE_FAN),
 * baza inchisa tot cu un evantai de triunghiuri.
 * Sagetile stanga/dreapta rotesc conul in jurul lui y.
 */
#include "glos.h"

#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

#define PI 3.14159265

void myinit(void);
void CALLBACK display(void);
void CALLBACK myReshape(GLsizei w, GLsizei h);
void CALLBACK RotesteStanga(void);
void CALLBACK RotesteDreapta(void);

static GLfloat unghi = 0;

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glEnable(GL_DEPTH_TEST);
}

void CALLBACK RotesteStanga(void)
{
    unghi = unghi - 10;
}

void CALLBACK RotesteDreapta(void)
{
    unghi = unghi + 10;
}

void CALLBACK display(void)
{
    int i;
    double u;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(25, 1, 0, 0);
    glRotatef(unghi, 0, 1, 0);

    /* mantaua: varful pe axa y */
    glColor3f(0.9, 0.6, 0.1);
    glPushMatrix();
    glTranslatef(0.0, -60.0, 0.0);
    glRotatef(-90.0, 1.0, 0.0, 0.0);
    auxSolidCone(80.0, 180.0);
    glPopMatrix();

    /* baza */
    glColor3f(0.0, 0.6, 0.0);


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
                160.0 * (GLfloat)h / (GLfloat)w, -200.0, 200.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -200.0, 200.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Con");
    myinit();
    auxKeyFunc(AUX_LEFT, RotesteStanga);
    auxKeyFunc(AUX_RIGHT, RotesteDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
