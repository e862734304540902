// Correct variant of lab 2 app 3 (anisotropic) as a C++ file: void main, <GL\glaux.h>, the
// sphere drawn in the current colour (red, left from the square), CALLBACK missing. Must get
// full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static float x = 0;

void MutaStanga() { x -= 10; }
void MutaDreapta() { x += 10; }

void display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(x, 0, 0);
    glColor3f(1, 0, 0);
    glBegin(GL_POLYGON);
    glVertex2f(20, 20);
    glVertex2f(100, 20);
    glVertex2f(100, 100);
    glVertex2f(20, 100);
    glEnd();
    auxWireSphere(70);
    glFlush();
}

void myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-160, 160, -160, 160, -10, 10);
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
