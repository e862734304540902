// Correct variant of lab 2 app 4 as a C++ file: void main, <GL\glaux.h>, CALLBACK missing,
// the vertices listed clockwise, a deep z range. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

GLfloat x = 0;

void MutaStanga() { x = x - 10; }
void MutaDreapta() { x = x + 10; }

void display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(x, 0, 0);
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    glVertex2f(0.0, 0.0);
    glVertex2f(20.0, 100.0);
    glVertex2f(100.0, 100.0);
    glVertex2f(100.0, 20.0);
    glEnd();
    glFlush();
}

void myReshape(GLsizei w, GLsizei h)
{
    if (h == 0) h = 1;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(0, 320, 0, 320.0 * h / w, -100, 100);
    else
        glOrtho(0, 320.0 * w / h, 0, 320, -100, 100);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 200);
    auxInitWindow("Un patrat");
    glClearColor(1, 1, 1, 1);
    auxKeyFunc(AUX_LEFT, MutaStanga);
    auxKeyFunc(AUX_RIGHT, MutaDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
