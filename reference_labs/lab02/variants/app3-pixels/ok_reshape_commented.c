/* Correct variant of lab 2 app 3 (pixels), written differently from the reference: both
 * myReshape functions of patrat.c kept in a comment with their auxReshapeFunc call, a wire cube
 * instead of the sphere, other names. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLfloat tx = 0;

void CALLBACK Stanga(void) { tx -= 10; }
void CALLBACK Dreapta(void) { tx += 10; }

void CALLBACK Afiseaza(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(tx, 0.0, 0.0);
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    glVertex2f(20.0, 20.0);
    glVertex2f(100.0, 20.0);
    glVertex2f(100.0, 100.0);
    glVertex2f(20.0, 100.0);
    glEnd();
    glColor3f(0.0, 0.0, 0.0);
    auxWireCube(60.0);
    glFlush();
}

/*
void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-160.0, 160.0, -160.0, 160.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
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
*/

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(300, 300, 300, 200);
    auxInitWindow("Pixeli");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    auxKeyFunc(AUX_LEFT, Stanga);
    auxKeyFunc(AUX_RIGHT, Dreapta);
    /* auxReshapeFunc(myReshape); */
    auxMainLoop(Afiseaza);
    return 0;
}
