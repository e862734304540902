/*
 * TEST_ADANCIME.c
 * Doua triunghiuri care se intersecteaza in spatiu: varfurile din stanga
 * ale triunghiului rosu sunt in fata (z = 50), iar varful lui din dreapta
 * este in spate (z = -50); triunghiul verde este asezat invers.
 * Testul de adancime este activat (AUX_DEPTH, GL_DEPTH_TEST, glClear).
 */
/* Reconstruction from the manual's description of lab 7 (see README). */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glEnable(GL_DEPTH_TEST);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glBegin(GL_TRIANGLES);
        glColor3f(1.0, 0.0, 0.0);
        glVertex3f(-100.0, 80.0, 50.0);
        glVertex3f(-100.0, -80.0, 50.0);
        glVertex3f(120.0, 0.0, -50.0);

        glColor3f(0.0, 1.0, 0.0);
        glVertex3f(100.0, 80.0, 50.0);
        glVertex3f(-120.0, 0.0, -50.0);
        glVertex3f(100.0, -80.0, 50.0);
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
                160.0 * (GLfloat)h / (GLfloat)w, -100.0, 100.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void main(void)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Test de adancime");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
