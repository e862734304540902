// Correct variant of lab 11 app 1 as a C++ file: void main, <GL\glaux.h>, the colours as arrays
// given with glColor4fv, the factors set once in main and changed by key f to (GL_ONE, GL_ONE)
// and back. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static const GLfloat red[4] = { 1, 0, 0, 0.75f }, green[4] = { 0, 1, 0, 0.75f };
static bool additive = false;

void CALLBACK toggle()
{
    additive = !additive;
    if (additive) glBlendFunc(GL_ONE, GL_ONE);
    else glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4fv(red);
    glRectf(0, 0, 0.5f, 1);
    glColor4fv(green);
    glRectf(0, 0, 1, 0.5f);
    glColor4fv(green);
    glRectf(0.5f, 0.5f, 1, 1);
    glColor4fv(red);
    glRectf(0.5f, 0.5f, 1, 1);
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h) gluOrtho2D(0, 1, 0, (double)h / w);
    else gluOrtho2D(0, (double)w / h, 0, 1);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("amestec");
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glShadeModel(GL_FLAT);
    glClearColor(0, 0, 0, 0);
    auxKeyFunc(AUX_f, toggle);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
