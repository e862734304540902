// Correct variant of lab 2 app 3 (isotropic) as a C++ file: void main, <GL\glaux.h>, a grey
// auxSolidSphere (flat, unlit) drawn before the square, a z range of -100..100. Must get full
// marks.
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
    glColor3f(0.5, 0.5, 0.5);
    auxSolidSphere(60.0);
    glColor3f(1, 0, 0);
    glBegin(GL_QUADS);
    glVertex2f(20, 20);
    glVertex2f(100, 20);
    glVertex2f(100, 100);
    glVertex2f(20, 100);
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
        glOrtho(-160, 160, -160.0 * h / w, 160.0 * h / w, -100, 100);
    else
        glOrtho(-160.0 * w / h, 160.0 * w / h, -160, 160, -100, 100);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 200);
    auxInitWindow("Un patrat");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    auxKeyFunc(AUX_LEFT, MutaStanga);
    auxKeyFunc(AUX_RIGHT, MutaDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
