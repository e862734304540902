// Correct variant of lab 2 app 1 as a C++ file: void main, <GL\glaux.h>, the vertices listed in
// another order, one handler body shared through a helper. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

struct Pozitie { float x, y; } p = {0, 0};

static void muta(float ddx, float ddy) { p.x += ddx; p.y += ddy; }
void CALLBACK MutaStanga() { muta(-10, 0); }
void CALLBACK MutaDreapta() { muta(10, 0); }
void CALLBACK MutaSus() { muta(0, 10); }
void CALLBACK MutaJos() { muta(0, -10); }

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(p.x, p.y, 0);
    glColor3f(1, 0, 0);
    glBegin(GL_POLYGON);
    glVertex2f(100, 100);
    glVertex2f(20, 100);
    glVertex2f(20, 20);
    glVertex2f(100, 20);
    glEnd();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    GLfloat r = (GLfloat)w / (GLfloat)h;
    if (w <= h)
        glOrtho(-160.0, 160.0, -160.0 / r, 160.0 / r, -10.0, 10.0);
    else
        glOrtho(-160.0 * r, 160.0 * r, -160.0, 160.0, -10.0, 10.0);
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
    auxKeyFunc(AUX_UP, MutaSus);
    auxKeyFunc(AUX_DOWN, MutaJos);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
