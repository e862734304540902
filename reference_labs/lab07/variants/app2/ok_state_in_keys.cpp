// Correct variant of lab 7 app 2 as a C++ file: void main, <GL\glaux.h>, the culling state set
// in the key functions (display only draws), both rectangles kept visible by switching the
// front face with glFrontFace(GL_CW) around the clockwise one, another window position.
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static bool ambele = false;

void CALLBACK tasta0() { glDisable(GL_CULL_FACE); ambele = false; }
void CALLBACK tastaF() { glEnable(GL_CULL_FACE); glCullFace(GL_FRONT); ambele = false; }
void CALLBACK tastaB() { glEnable(GL_CULL_FACE); glCullFace(GL_BACK); ambele = false; }
void CALLBACK tastaV() { glEnable(GL_CULL_FACE); glCullFace(GL_BACK); ambele = true; }

void dreptunghi(float x0, float x1, bool invers)
{
    glBegin(GL_QUADS);
    if (!invers) {
        glVertex2f(x0, -60); glVertex2f(x1, -60); glVertex2f(x1, 60); glVertex2f(x0, 60);
    } else {
        glVertex2f(x0, -60); glVertex2f(x0, 60); glVertex2f(x1, 60); glVertex2f(x1, -60);
    }
    glEnd();
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0, 0);
    dreptunghi(-140, -20, false);
    if (ambele) glFrontFace(GL_CW);
    glColor3f(0, 0, 1);
    dreptunghi(20, 140, true);
    glFrontFace(GL_CCW);
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (h == 0) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-160, 160, -160.0 * h / w, 160.0 * h / w, -10, 10);
    else
        glOrtho(-160.0 * w / h, 160.0 * w / h, -160, 160, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(200, 100, 400, 250);
    auxInitWindow("Fete eliminate");
    glClearColor(0, 0, 0, 1);
    auxKeyFunc(AUX_0, tasta0);
    auxKeyFunc(AUX_f, tastaF);
    auxKeyFunc(AUX_b, tastaB);
    auxKeyFunc(AUX_v, tastaV);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
