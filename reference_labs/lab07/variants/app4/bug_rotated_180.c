/* Buggy variant of lab 7 app 4: the scene is "seen from behind" by turning it 180 degrees
 * about y instead of changing the depth comparison with glDepthFunc: the far side is shown,
 * but not the way the task asks (and not mirrored as the reversed depth test shows it). Must
 * lose from_behind and depth_func. */
/*
 * Laborator 7, Aplicatia 4: reuniunea cubului cu o sfera care il depaseste
 * (auxSolidSphere(0.6)), cu testul de adancime; dublu buffer (AUX_DOUBLE +
 * auxSwapBuffers), rotatie din auxIdleFunc.
 * tasta c: fara eliminarea fetelor / se elimina fetele spate / fetele fata;
 * tasta v: scena vazuta din spate: glDepthFunc(GL_GREATER) si adancimea
 *          se sterge la 0 in loc de 1.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int cull = 0;      /* 0 fara, 1 GL_BACK, 2 GL_FRONT */
static int dinSpate = 0;
static GLfloat unghi = 0;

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

void CALLBACK SchimbaVederea(void)
{
    dinSpate = !dinSpate;
}

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glEnable(GL_DEPTH_TEST);
}

void CALLBACK display(void)
{
    if (cull == 0) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(cull == 1 ? GL_BACK : GL_FRONT);
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glPushMatrix();
    if (dinSpate) {
        glRotatef(40.0, 0.0, 1.0, 0.0);
        glRotatef(-30.0, 1.0, 0.0, 0.0);
        glRotatef(180.0, 0.0, 1.0, 0.0);
        glRotatef(30.0, 1.0, 0.0, 0.0);
        glRotatef(-40.0, 0.0, 1.0, 0.0);
    }
    glRotatef(unghi, 1, 1, 1);
    deseneazaCub();
    glColor3f(0.9, 0.6, 0.1);
    auxSolidSphere(0.6);
    glPopMatrix();

    auxSwapBuffers();
}

void CALLBACK IdleFunction(void)
{
    unghi = unghi + 5;
    if (unghi >= 360) unghi = unghi - 360;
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
    glRotatef(30.0, 1.0, 0.0, 0.0);
    glRotatef(-40.0, 0.0, 1.0, 0.0);
}

void main(void)
{
    auxInitDisplayMode(AUX_DOUBLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Cub si sfera");
    myinit();
    auxKeyFunc(AUX_c, SchimbaEliminarea);
    auxKeyFunc(AUX_v, SchimbaVederea);
    auxReshapeFunc(myReshape);
    auxIdleFunc(IdleFunction);
    auxMainLoop(display);
}
