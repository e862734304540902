// Correct variant of lab 8 app 3 as a C++ file: void main, <GL\glaux.h>, the list index from
// glGenLists, glPushAttrib(GL_ALL_ATTRIB_BITS), the translation with glTranslated in the loop,
// the triangle's vertices in another order. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

GLuint triunghi;

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 1, 0);
    glPushMatrix();
    for (int i = 0; i < 10; i++) {
        glCallList(triunghi);
        glTranslated(1.5, 0, 0);
    }
    glPopMatrix();
    glBegin(GL_LINES);
    glVertex2f(0, 0.5f);
    glVertex2f(15, 0.5f);
    glEnd();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        gluOrtho2D(0.0, 2.0, -0.5 * h / w, 1.5 * h / w);
    else
        gluOrtho2D(0.0, 2.0 * w / h, -0.5, 1.5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(50, 50, 400, 50);
    auxInitWindow("Liste");
    triunghi = glGenLists(1);
    glNewList(triunghi, GL_COMPILE);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glPushMatrix();
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(1, 0);
    glVertex2f(0, 1);
    glVertex2f(0, 0);
    glEnd();
    glPopMatrix();
    glPopAttrib();
    glEndList();
    glShadeModel(GL_FLAT);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
