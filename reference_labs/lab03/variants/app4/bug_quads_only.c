/* Buggy variant of lab 3 app 4: the four sides drawn with GL_QUADS (each corner given twice),
 * not with the cylinder's GL_QUAD_STRIP. Must lose quad_strip. */
/*
 * Laborator 3, Aplicatia 4: paralelipiped din codul cilindrului: din cele
 * 360 de puncte se iau doar 4, la 90 de grade unul de altul (45, 135, 225, 315).
 * Sagetile stanga/dreapta il rotesc in jurul lui y.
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

    /* fetele laterale: GL_QUAD_STRIP pe punctele 45, 135, 225, 315 (si inapoi la 45) */
    glBegin(GL_QUADS);
    for (i = 45; i < 405; i += 90) {
        double v = (i + 90) * PI / 180.0;
        u = i * PI / 180.0;
        glColor3f(0.5 + 0.5 * cos(u), 0.5 + 0.5 * sin(u), 0.3);
        glVertex3f(80.0 * cos(u), 60.0, 80.0 * sin(u));
        glVertex3f(80.0 * cos(u), -60.0, 80.0 * sin(u));
        glVertex3f(80.0 * cos(v), -60.0, 80.0 * sin(v));
        glVertex3f(80.0 * cos(v), 60.0, 80.0 * sin(v));
    }
    glEnd();

    /* capacele */
    glColor3f(0.0, 0.0, 0.8);
    glBegin(GL_QUADS);
    for (i = 45; i < 405; i += 90) {
        u = i * PI / 180.0;
        glVertex3f(80.0 * cos(u), 60.0, 80.0 * sin(u));
    }
    for (i = 45; i < 405; i += 90) {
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
    auxInitWindow("Paralelipiped");
    myinit();
    auxKeyFunc(AUX_LEFT, RotesteStanga);
    auxKeyFunc(AUX_RIGHT, RotesteDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
