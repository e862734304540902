/* Buggy variant of lab 7 app 3 (variant 2): the cube is turned from an idle function, as in
 * variant 1, instead of a loop with Sleep inside display. Must lose uses_loop. */
/*
 * Laborator 7, Aplicatia 3, varianta 2: acelasi cub (adancime, fete fata
 * eliminate, eroarea corectata, functia deseneazaCub), rotit dintr-o bucla
 * in display() cu Sleep(70). Bucla blocheaza aplicatia pana se termina.
 * Vizualizarea din cub.c (rotatiile de 30 si -40 de grade) e data in myReshape,
 * ca rotatia din bucla (glPushMatrix/glRotatef/glPopMatrix) sa porneasca din
 * pozitia cubului din cub.c.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

void deseneazaCub(void)
{
    glBegin(GL_QUADS);
        /* fata */
        glColor3f(1.0, 0.0, 0.0);
        glVertex3f(-0.5, -0.5, 0.5);
        glVertex3f(0.5, -0.5, 0.5);
        glVertex3f(0.5, 0.5, 0.5);
        glVertex3f(-0.5, 0.5, 0.5);
        /* spate */
        glColor3f(0.0, 1.0, 0.0);
        glVertex3f(-0.5, -0.5, -0.5);
        glVertex3f(-0.5, 0.5, -0.5);
        glVertex3f(0.5, 0.5, -0.5);
        glVertex3f(0.5, -0.5, -0.5);
        /* dreapta: varfurile erau date in sensul acelor de ceasornic (eroarea) */
        glColor3f(0.0, 0.0, 1.0);
        glVertex3f(0.5, -0.5, 0.5);
        glVertex3f(0.5, -0.5, -0.5);
        glVertex3f(0.5, 0.5, -0.5);
        glVertex3f(0.5, 0.5, 0.5);
        /* stanga */
        glColor3f(1.0, 1.0, 0.0);
        glVertex3f(-0.5, -0.5, -0.5);
        glVertex3f(-0.5, -0.5, 0.5);
        glVertex3f(-0.5, 0.5, 0.5);
        glVertex3f(-0.5, 0.5, -0.5);
        /* sus */
        glColor3f(1.0, 0.0, 1.0);
        glVertex3f(-0.5, 0.5, 0.5);
        glVertex3f(0.5, 0.5, 0.5);
        glVertex3f(0.5, 0.5, -0.5);
        glVertex3f(-0.5, 0.5, -0.5);
        /* jos */
        glColor3f(0.0, 1.0, 1.0);
        glVertex3f(-0.5, -0.5, -0.5);
        glVertex3f(0.5, -0.5, -0.5);
        glVertex3f(0.5, -0.5, 0.5);
        glVertex3f(-0.5, -0.5, 0.5);
    glEnd();
}

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
}

static int i = 0;

void CALLBACK display(void)
{
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glPushMatrix();
        glRotatef(i, 1, 1, 1);
        deseneazaCub();
        glPopMatrix();
        glFlush();
}

void CALLBACK IdleFunction(void)
{
    Sleep(70);
    i = (i + 1) % 360;
    display();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-1.0, 1.0, -1.0 * (GLfloat)h / (GLfloat)w,
                1.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-1.0 * (GLfloat)w / (GLfloat)h,
                1.0 * (GLfloat)w / (GLfloat)h, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(30.0, 1.0, 0.0, 0.0);   /* vizualizarea din cub.c */
    glRotatef(-40.0, 0.0, 1.0, 0.0);
}

void main(void)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Cub - bucla cu Sleep");
    myinit();
    auxReshapeFunc(myReshape);
    auxIdleFunc(IdleFunction);
    auxMainLoop(display);
}
