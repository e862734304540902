/* Buggy variant of lab 7 app 3 (variant 1): display starts with glLoadIdentity and the view of
 * cub.c, as cub.c did, so the rotation the idle function adds to the matrix is thrown away at
 * every frame: the cube never turns. Must lose rotates and keeps_turning. */
/*
 * Laborator 7, Aplicatia 3, varianta 1: cubul cu testul de adancime activat,
 * fetele fata eliminate, eroarea de modelare corectata (fata din dreapta),
 * modelarea cubului intr-o functie, rotit din functia Idle (auxIdleFunc).
 * tasta c: schimba fetele eliminate (fata / spate / niciuna).
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int cull = 0;   /* 0 GL_FRONT, 1 GL_BACK, 2 fara eliminare */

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

void CALLBACK SchimbaEliminarea(void)
{
    cull = (cull + 1) % 3;
}

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
}

void CALLBACK display(void)
{
    if (cull == 2) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(cull == 0 ? GL_FRONT : GL_BACK);
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(30.0, 1.0, 0.0, 0.0);
    glRotatef(-40.0, 0.0, 1.0, 0.0);
    deseneazaCub();
    auxSwapBuffers();
}

void CALLBACK IdleFunction(void)
{
    glRotatef(30, 1, 1, 1);
    display();
    Sleep(300);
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
}

void main(void)
{
    auxInitDisplayMode(AUX_DOUBLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Cub - auxIdleFunc");
    myinit();
    auxKeyFunc(AUX_c, SchimbaEliminarea);
    auxReshapeFunc(myReshape);
    auxIdleFunc(IdleFunction);
    auxMainLoop(display);
}
