/* Buggy variant of lab 3 app 3: GL_TRIANGLES with the apex repeated in every triangle, and the
 * base as a GL_POLYGON, instead of the GL_TRIANGLE_FAN the task asks for (the picture is about
 * the same). Must lose triangle_fan. */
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
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 360; i++) {
        double v = (i + 1) * PI / 180.0;
        u = i * PI / 180.0;
        glColor3f(1.0, 1.0, 0.0);
        glVertex3f(0.0, 120.0, 0.0);
        glColor3f(0.5 + 0.5 * cos(u), 0.2, 0.5 - 0.5 * cos(u));
        glVertex3f(80.0 * cos(u), -60.0, 80.0 * sin(u));
        glColor3f(0.5 + 0.5 * cos(v), 0.2, 0.5 - 0.5 * cos(v));
        glVertex3f(80.0 * cos(v), -60.0, 80.0 * sin(v));
    }
    glEnd();

    /* baza */
    glColor3f(0.0, 0.6, 0.0);
    glBegin(GL_POLYGON);
    for (i = 0; i < 360; i++) {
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
