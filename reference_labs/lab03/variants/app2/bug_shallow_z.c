/* Buggy variant of lab 3 app2: the view volume of patrat.c is kept, z from -10 to 10, so the
 * cylinder (radius 80) is cut by the near and far planes. Must lose deep_view_volume. */
/*
 * Laborator 3, Aplicatia 2: cilindru cu axa y, infasurat de dreptunghiuri
 * (GL_QUAD_STRIP pe 360 de puncte). Volumul de vizualizare are adancime
 * suficienta pe z. Sagetile stanga/dreapta rotesc cilindrul in jurul lui y.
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

    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 360; i++) {
        u = i * PI / 180.0;
        /* culoarea variaza cu unghiul ca sa se vada infasurarea */
        glColor3f(0.5 + 0.5 * cos(u), 0.2, 0.5 - 0.5 * cos(u));
        glVertex3f(80.0 * cos(u), 80.0, 80.0 * sin(u));
        glVertex3f(80.0 * cos(u), -80.0, 80.0 * sin(u));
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
                160.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Cilindru");
    myinit();
    auxKeyFunc(AUX_LEFT, RotesteStanga);
    auxKeyFunc(AUX_RIGHT, RotesteDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
