/* Correct variant of lab 2 app 3 (anisotropic), written differently from the reference: a wire
 * torus instead of the sphere, a deeper z range, other names, the isotropic reshape deleted
 * rather than commented. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLfloat pozitie = 0;

void CALLBACK stanga(void) { pozitie = pozitie - 10; }
void CALLBACK dreapta(void) { pozitie = pozitie + 10; }

void CALLBACK deseneaza(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(pozitie, 0.0, 0.0);
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    glVertex2f(20.0, 20.0);
    glVertex2f(100.0, 20.0);
    glVertex2f(100.0, 100.0);
    glVertex2f(20.0, 100.0);
    glEnd();
    glColor3f(0.0, 0.0, 0.0);
    auxWireTorus(15.0, 45.0);
    glFlush();
}

void CALLBACK anizotrop(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-160.0, 160.0, -160.0, 160.0, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(50, 50, 320, 320);
    auxInitWindow("Anizotrop");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    auxKeyFunc(AUX_LEFT, stanga);
    auxKeyFunc(AUX_RIGHT, dreapta);
    auxReshapeFunc(anizotrop);
    auxMainLoop(deseneaza);
    return 0;
}
