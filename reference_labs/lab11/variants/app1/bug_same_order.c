/* Buggy variant of lab 11 app 1: the upper-right square gets red and green in the same order as
 * the lower-left one, so the two come out alike. Must lose upper_right. */
/*
 * Laborator 11, Aplicatia 1: amestec.c cu toate combinatiile de factori din
 * tabelul 1. Tasta f trece la urmatoarea pereche (sursa, destinatie); tasta
 * SPACE revine la GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA.
 * Stanga-jos: 0.25*(0.75, 0, 0) + 0.75*(0, 1, 0) = (0.1875, 0.75, 0);
 * dreapta-sus: (0.75, 0.1875, 0).
 * Dreptunghiul rosu acopera jumatatea stanga, cel verde jumatatea de jos:
 * patratul stanga-jos primeste rosu apoi verde; patratul dreapta-sus este
 * desenat de doua ori, verde apoi rosu. Rezulta patru patrate diferit colorate.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLenum factori[][2] = {
    { GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA },
    { GL_ONE, GL_ZERO },
    { GL_ONE, GL_ONE },
    { GL_SRC_ALPHA, GL_ONE },
    { GL_DST_COLOR, GL_ZERO },
    { GL_ONE_MINUS_DST_COLOR, GL_SRC_COLOR },
    { GL_ONE, GL_ONE_MINUS_SRC_COLOR },
    { GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA },
    { GL_SRC_ALPHA_SATURATE, GL_ONE } };
static int pereche = 0;

void CALLBACK UrmatoareaPereche(void)
{
    pereche = (pereche + 1) % (sizeof(factori) / sizeof(factori[0]));
}

void CALLBACK PerecheaInitiala(void)
{
    pereche = 0;
}

void myinit(void)
{
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glShadeModel(GL_FLAT);
    glClearColor(0.0, 0.0, 0.0, 0.0);
}

void CALLBACK display(void)
{
    glBlendFunc(factori[pereche][0], factori[pereche][1]);
    glClear(GL_COLOR_BUFFER_BIT);

    glColor4f(1.0, 0.0, 0.0, 0.75);
    glRectf(0.0, 0.0, 0.5, 1.0);

    glColor4f(0.0, 1.0, 0.0, 0.75);
    glRectf(0.0, 0.0, 1.0, 0.5);

    /* patratul dreapta-sus: aceleasi culori in ordine inversa */
    glColor4f(1.0, 0.0, 0.0, 0.75);
    glRectf(0.5, 0.5, 1.0, 1.0);

    glColor4f(0.0, 1.0, 0.0, 0.75);
    glRectf(0.5, 0.5, 1.0, 1.0);


    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        gluOrtho2D(0.0, 1.0, 0.0, 1.0 * (GLfloat) h / (GLfloat) w);
    else
        gluOrtho2D(0.0, 1.0 * (GLfloat) w / (GLfloat) h, 0.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Amestec");
    myinit();
    auxKeyFunc(AUX_f, UrmatoareaPereche);
    auxKeyFunc(AUX_SPACE, PerecheaInitiala);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
