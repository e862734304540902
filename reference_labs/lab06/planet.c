/*
 * planet.c
 * Programul arata cum se compun transformarile pentru un sistem solar:
 * sagetile stanga/dreapta rotesc planeta in jurul Soarelui (year),
 * sus/jos o rotesc in jurul axei proprii (day).
 */
/* Reconstruction after the first-edition Programming Guide's planet.c (see README). */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int year = 0, day = 0;

void CALLBACK dayAdd(void)
{
    day = (day + 10) % 360;
}

void CALLBACK daySubtract(void)
{
    day = (day - 10) % 360;
}

void CALLBACK yearAdd(void)
{
    year = (year + 5) % 360;
}

void CALLBACK yearSubtract(void)
{
    year = (year - 5) % 360;
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);

    glColor3f(1.0, 1.0, 1.0);
    glPushMatrix();
    auxWireSphere(1.0);                           /* soarele */
    glRotatef((GLfloat) year, 0.0, 1.0, 0.0);
    glTranslatef(2.0, 0.0, 0.0);
    glRotatef((GLfloat) day, 0.0, 1.0, 0.0);
    auxWireSphere(0.2);                           /* planeta */
    glPopMatrix();
    glFlush();
}

void myinit(void)
{
    glShadeModel(GL_FLAT);
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -5.0);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow(argv[0]);
    myinit();
    auxKeyFunc(AUX_LEFT, yearSubtract);
    auxKeyFunc(AUX_RIGHT, yearAdd);
    auxKeyFunc(AUX_UP, dayAdd);
    auxKeyFunc(AUX_DOWN, daySubtract);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
