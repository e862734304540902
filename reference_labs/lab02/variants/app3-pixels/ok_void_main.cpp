// Correct variant of lab 2 app 3 (pixels) as a C++ file: void main, <GL\glaux.h>, <windows.h>
// instead of glos.h, a solid sphere. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

float x = 0;

void CALLBACK MutaStanga() { x = x - 10; }
void CALLBACK MutaDreapta() { x = x + 10; }

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(x, 0, 0);
    glColor3f(1, 0, 0);
    glBegin(GL_QUADS);
    glVertex2f(100, 100);
    glVertex2f(20, 100);
    glVertex2f(20, 20);
    glVertex2f(100, 20);
    glEnd();
    glColor3f(0, 0, 1);
    auxSolidSphere(40);
    glFlush();
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 200);
    auxInitWindow("Un patrat");
    glClearColor(1, 1, 1, 1);
    auxKeyFunc(AUX_LEFT, MutaStanga);
    auxKeyFunc(AUX_RIGHT, MutaDreapta);
    auxMainLoop(display);
}
