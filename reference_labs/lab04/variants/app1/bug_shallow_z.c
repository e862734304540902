/* Buggy variant of lab 4 app 1: the view volume of patrat.c is kept, z from -10 to 10, so only
 * a thin strip of the sphere of radius 100 is drawn. Must lose whole_sphere. */
/*
 * Laborator 4, Aplicatia 1: o sfera GLU (gluSphere) in locul patratului.
 * Volumul de vizualizare are adancime cat diametrul sferei.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

void myinit(void);
void CALLBACK display(void);
void CALLBACK myReshape(GLsizei w, GLsizei h);
void CALLBACK MutaStanga(void);
void CALLBACK MutaDreapta(void);

static GLfloat x = 0;
GLUquadricObj *q;

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
    q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_LINE);
}

void CALLBACK MutaStanga(void)
{
    x = x - 10;
}

void CALLBACK MutaDreapta(void)
{
    x = x + 10;
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);

    glLoadIdentity();
    glTranslatef(x, 0.0, 0.0);
    glRotatef(70, 1, 0, 0);

    glColor3f(1.0, 0.0, 0.0);
    gluSphere(q, 100.0, 20, 16);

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
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Sfera");
    myinit();
    auxKeyFunc(AUX_LEFT, MutaStanga);
    auxKeyFunc(AUX_RIGHT, MutaDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
