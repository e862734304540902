// Correct variant of lab 4 app 1 as a C++ file: void main, <GL\glaux.h>, the quadric created
// on the first display and deleted by an ESC handler, GLU_LINE, glTranslated kept from
// patrat.c, the sphere tilted 30 degrees. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static GLUquadric *q = 0;
static double x = 0;

void CALLBACK MutaStanga() { x -= 10; }
void CALLBACK MutaDreapta() { x += 10; }
void CALLBACK Iesire()
{
    if (q) gluDeleteQuadric(q);
    q = 0;
}

void CALLBACK display()
{
    if (!q) {
        q = gluNewQuadric();
        gluQuadricDrawStyle(q, GLU_LINE);
    }
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslated(x, 0, 0);
    glRotated(30, 1, 0, 0);
    glColor3f(0, 0, 0.6f);
    gluSphere(q, 90, 24, 24);
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double r = (double)w / h;
    if (r <= 1)
        glOrtho(-160, 160, -160 / r, 160 / r, -100, 100);
    else
        glOrtho(-160 * r, 160 * r, -160, 160, -100, 100);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Sfera");
    glClearColor(1, 1, 1, 1);
    auxKeyFunc(AUX_LEFT, MutaStanga);
    auxKeyFunc(AUX_RIGHT, MutaDreapta);
    auxKeyFunc(AUX_ESCAPE, Iesire);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
