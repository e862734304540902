/* Buggy variant of lab 7 app 1: the o key swaps the colours of the triangles instead of the
 * order in which they are specified: the shapes stay, the colours change places. Must lose
 * no_depth_green_first and depth_green_first. */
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
    if (ordine) glColor3f(0.0, 1.0, 0.0); else glColor3f(1.0, 0.0, 0.0);
    glVertex3f(-100.0, 80.0, 50.0);
    glVertex3f(-100.0, -80.0, 50.0);
    glVertex3f(120.0, 0.0, -50.0);
}

static void triunghiVerde(void)
{
    if (ordine) glColor3f(1.0, 0.0, 0.0); else glColor3f(0.0, 1.0, 0.0);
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
    triunghiRosu();
    triunghiVerde();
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
    auxKeyFunc(AUX_d, ComutaAdancime);
    auxKeyFunc(AUX_o, ComutaOrdine);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
