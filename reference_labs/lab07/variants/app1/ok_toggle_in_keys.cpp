// Correct variant of lab 7 app 1 as a C++ file: void main, <GL\glaux.h>, the depth test switched
// with glEnable/glDisable in the key function instead of display, each triangle in its own
// glBegin/glEnd, the vertices of each triangle in another order, another window position.
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

bool cuAdancime = false;
bool verdeIntai = false;

void CALLBACK tastaD()
{
    cuAdancime = !cuAdancime;
    if (cuAdancime) glEnable(GL_DEPTH_TEST);
    else glDisable(GL_DEPTH_TEST);
}

void CALLBACK tastaO() { verdeIntai = !verdeIntai; }

void rosu()
{
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex3f(120, 0, -50);
    glVertex3f(-100, 80, 50);
    glVertex3f(-100, -80, 50);
    glEnd();
}

void verde()
{
    glColor3f(0, 1, 0);
    glBegin(GL_TRIANGLES);
    glVertex3f(-120, 0, -50);
    glVertex3f(100, -80, 50);
    glVertex3f(100, 80, 50);
    glEnd();
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (verdeIntai) { verde(); rosu(); }
    else { rosu(); verde(); }
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (h == 0) h = 1;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-160.0, 160.0, -160.0 * h / w, 160.0 * h / w, -100.0, 100.0);
    else
        glOrtho(-160.0 * w / h, 160.0 * w / h, -160.0, 160.0, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(100, 50, 300, 300);
    auxInitWindow("Aplicatia 1");
    glClearColor(1, 1, 1, 1);
    auxKeyFunc(AUX_d, tastaD);
    auxKeyFunc(AUX_o, tastaO);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
