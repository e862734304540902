/* Buggy variant of lab 6 app 2: the 30 degree rotation about (1, 1, 1) is applied to the sun
 * alone, inside its own push/pop, not to the whole scene. Must lose planet_placed. */
/*
 * Laborator 6, Aplicatia 2: planeta cu un satelit care se roteste in jurul
 * planetei, in jurul axei proprii si odata cu planeta in jurul Soarelui.
 * Axele polilor sunt paralele cu y; toata scena e rotita cu 30 de grade in
 * jurul axei prin origine si (1,1,1).
 * stanga/dreapta: anul; sus/jos: ziua; l: luna (satelitul in jurul planetei).
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int year = 0, day = 0, month = 0;

void CALLBACK dayAdd(void) { day = (day + 10) % 360; }
void CALLBACK daySubtract(void) { day = (day - 10) % 360; }
void CALLBACK yearAdd(void) { year = (year + 5) % 360; }
void CALLBACK yearSubtract(void) { year = (year - 5) % 360; }
void CALLBACK monthAdd(void) { month = (month + 20) % 360; }

/* gluSphere are polii pe z: se rotesc pe y */
static void corp(GLdouble raza)
{
    glPushMatrix();
    glRotatef(-90.0, 1.0, 0.0, 0.0);
    auxWireSphere(raza);
    glPopMatrix();
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);

    glPushMatrix();
    glColor3f(1.0, 1.0, 0.0);
    glPushMatrix();
    glRotatef(30.0, 1.0, 1.0, 1.0);
    corp(1.0);                                     /* soarele */
    glPopMatrix();

    glRotatef((GLfloat) year, 0.0, 1.0, 0.0);
    glTranslatef(2.0, 0.0, 0.0);
    glPushMatrix();
    glRotatef((GLfloat) day, 0.0, 1.0, 0.0);
    glColor3f(0.3, 0.6, 1.0);
    corp(0.25);                                    /* planeta */
    glPopMatrix();

    glRotatef((GLfloat) month, 0.0, 1.0, 0.0);     /* satelitul urmeaza planeta */
    glTranslatef(0.5, 0.0, 0.0);
    glRotatef((GLfloat) day, 0.0, 1.0, 0.0);
    glColor3f(0.8, 0.8, 0.8);
    corp(0.08);                                    /* satelitul */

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
    auxInitWindow("Sistem solar");
    myinit();
    auxKeyFunc(AUX_LEFT, yearSubtract);
    auxKeyFunc(AUX_RIGHT, yearAdd);
    auxKeyFunc(AUX_UP, dayAdd);
    auxKeyFunc(AUX_DOWN, daySubtract);
    auxKeyFunc(AUX_l, monthAdd);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
