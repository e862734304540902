/* Buggy variant of lab 3 app 3: a step of 45 degrees, so the "cone" is an 8-sided pyramid.
 * Must lose enough_triangles. */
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
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0, 1.0, 0.0);
    glVertex3f(0.0, 120.0, 0.0);
    for (i = 0; i <= 360; i += 45) {
        u = i * PI / 180.0;
        glColor3f(0.5 + 0.5 * cos(u), 0.2, 0.5 - 0.5 * cos(u));
        glVertex3f(80.0 * cos(u), -60.0, 80.0 * sin(u));
    }
    glEnd();

    /* baza */
    glColor3f(0.0, 0.6, 0.0);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(0.0, -60.0, 0.0);
    for (i = 0; i <= 360; i += 45) {
        u = i * PI / 180.0;
        glVertex3f(80.0 * cos(u), -60.0, 80.0 * sin(u));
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
