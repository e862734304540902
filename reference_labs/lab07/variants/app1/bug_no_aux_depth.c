/* Buggy variant of lab 7 app 1: the window has no depth buffer (AUX_DEPTH missing from
 * auxInitDisplayMode): glEnable(GL_DEPTH_TEST) then has nothing to test against and the
 * triangle drawn last still covers the other. Must lose depth_green_first, depth_red_first
 * and depth_test. */
/*
 * Laborator 7, Aplicatia 1: cele doua triunghiuri cu si fara testul de
 * adancime, in ambele ordini de specificare.
 * tasta d: activeaza/dezactiveaza testul de adancime (initial dezactivat);
 * tasta o: schimba ordinea in care se deseneaza triunghiurile.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int adancime = 0;
static int ordine = 0;

void CALLBACK ComutaAdancime(void)
{
    adancime = !adancime;
}

void CALLBACK ComutaOrdine(void)
{
    ordine = !ordine;
}

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
}

static void triunghiRosu(void)
{
    glColor3f(1.0, 0.0, 0.0);
    glVertex3f(-100.0, 80.0, 50.0);
    glVertex3f(-100.0, -80.0, 50.0);
    glVertex3f(120.0, 0.0, -50.0);
}

static void triunghiVerde(void)
{
    glColor3f(0.0, 1.0, 0.0);
    glVertex3f(100.0, 80.0, 50.0);
    glVertex3f(-120.0, 0.0, -50.0);
    glVertex3f(100.0, -80.0, 50.0);
}

void CALLBACK display(void)
{
    if (adancime)
        glEnable(GL_DEPTH_TEST);
    else
        glDisable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glBegin(GL_TRIANGLES);
    if (ordine) {
        triunghiVerde();
        triunghiRosu();
    } else {
        triunghiRosu();
        triunghiVerde();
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
                160.0 * (GLfloat)h / (GLfloat)w, -100.0, 100.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void main(void)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Test de adancime");
    myinit();
    auxKeyFunc(AUX_d, ComutaAdancime);
    auxKeyFunc(AUX_o, ComutaOrdine);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
