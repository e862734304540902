/*
 * FETE_ELIMINATE.c
 * Doua dreptunghiuri: cel din stanga are varfurile date in sens trigonometric
 * (fata FRONT spre observator), cel din dreapta in sensul acelor de ceasornic
 * (fata BACK spre observator). Eliminarea fetelor nu este activata.
 */
/* Reconstruction from the manual's description of lab 7 (see README). */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

void myinit(void)
{
    glClearColor(0.0, 0.0, 0.0, 1.0);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);

    /* sens trigonometric (GL_CCW) */
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
        glVertex2f(-140.0, -60.0);
        glVertex2f(-20.0, -60.0);
        glVertex2f(-20.0, 60.0);
        glVertex2f(-140.0, 60.0);
    glEnd();

    /* sensul acelor de ceasornic (GL_CW) */
    glColor3f(0.0, 0.0, 1.0);
    glBegin(GL_QUADS);
        glVertex2f(20.0, -60.0);
        glVertex2f(20.0, 60.0);
        glVertex2f(140.0, 60.0);
        glVertex2f(140.0, -60.0);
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
                160.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void main(void)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 400, 250);
    auxInitWindow("Eliminarea fetelor");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
