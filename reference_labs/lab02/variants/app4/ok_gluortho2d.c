/* Correct variant of lab 2 app 4, written differently from the reference: gluOrtho2D instead
 * of glOrtho (the drawing is flat), the ratio computed once as a double, GL_POLYGON listing
 * the vertices from another one, another window position. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLfloat x = 0;

void CALLBACK MutaStanga(void) { x = x - 10; }
void CALLBACK MutaDreapta(void) { x = x + 10; }

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(x, 0.0, 0.0);
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_POLYGON);
    glVertex2f(100.0, 100.0);
    glVertex2f(20.0, 100.0);
    glVertex2f(0.0, 0.0);
    glVertex2f(100.0, 20.0);
    glEnd();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    double r;
    if (h == 0) return;
    r = (double)w / (double)h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (r <= 1.0)
        gluOrtho2D(0.0, 320.0, 0.0, 320.0 / r);
    else
        gluOrtho2D(0.0, 320.0 * r, 0.0, 320.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(120, 80, 400, 300);
    auxInitWindow("Originea in stanga-jos");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    auxKeyFunc(AUX_LEFT, MutaStanga);
    auxKeyFunc(AUX_RIGHT, MutaDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
