// Correct variant of lab 2 app 4 as a C++ file: void main, the centred isotropic glOrtho of
// patrat.c kept, and the origin carried to the lower-left corner by a glTranslatef on the
// projection matrix (half the volume's width and height). Must get full marks.
#include <windows.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static float x = 0;

void CALLBACK MutaStanga() { x -= 10; }
void CALLBACK MutaDreapta() { x += 10; }

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(x, 0, 0);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex2f(0, 0);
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
    float sx = 160, sy = 160;
    if (w <= h)
        sy = 160.0f * h / w;
    else
        sx = 160.0f * w / h;
    glOrtho(-sx, sx, -sy, sy, -10, 10);
    glTranslatef(-sx, -sy, 0);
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
