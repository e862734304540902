/*
 * robot.c
 * Programul arata cum se compun transformarile pentru un brat de robot:
 * sagetile stanga/dreapta rotesc bratul in umar, sus/jos antebratul in cot.
 */
/* Reconstruction after the first-edition Programming Guide's robot.c (see README). */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int shoulder = 0, elbow = 0;

void CALLBACK elbowAdd(void)
{
    elbow = (elbow + 5) % 360;
}

void CALLBACK elbowSubtract(void)
{
    elbow = (elbow - 5) % 360;
}

void CALLBACK shoulderAdd(void)
{
    shoulder = (shoulder + 5) % 360;
}

void CALLBACK shoulderSubtract(void)
{
    shoulder = (shoulder - 5) % 360;
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 1.0, 1.0);

    glPushMatrix();
    glTranslatef(-1.0, 0.0, 0.0);
    glRotatef((GLfloat) shoulder, 0.0, 0.0, 1.0);
    glTranslatef(1.0, 0.0, 0.0);
    auxWireBox(2.0, 0.4, 1.0);    /* bratul */

    glTranslatef(1.0, 0.0, 0.0);
    glRotatef((GLfloat) elbow, 0.0, 0.0, 1.0);
    glTranslatef(1.0, 0.0, 0.0);
    auxWireBox(2.0, 0.4, 1.0);    /* antebratul */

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
    gluPerspective(65.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -5.0);  /* transformarea de vizualizare */
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA);
    auxInitPosition(0, 0, 400, 400);
    auxInitWindow(argv[0]);
    myinit();
    auxKeyFunc(AUX_LEFT, shoulderSubtract);
    auxKeyFunc(AUX_RIGHT, shoulderAdd);
    auxKeyFunc(AUX_UP, elbowAdd);
    auxKeyFunc(AUX_DOWN, elbowSubtract);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
