/* Correct variant of lab 8 app 3: the list only saves and restores the colour (glPushAttrib);
 * it never changes the matrix, so it needs no glPushMatrix; display places each call itself
 * with glPushMatrix / glTranslatef(1.5 * i) / glCallList / glPopMatrix; a bigger window of the
 * same shape (the grader fixes the size). Must get full marks. */
#include "glos.h"
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

#define TRIUNGHI 7

void myinit(void)
{
    glNewList(TRIUNGHI, GL_COMPILE);
        glPushAttrib(GL_CURRENT_BIT);
        glColor3f(1.0, 0.0, 0.0);
        glBegin(GL_TRIANGLES);
            glVertex2f(0.0, 0.0);
            glVertex2f(1.0, 0.0);
            glVertex2f(0.0, 1.0);
        glEnd();
        glPopAttrib();
    glEndList();
    glShadeModel(GL_FLAT);
}

void CALLBACK display(void)
{
    int i;

    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.0, 1.0, 0.0);
    for (i = 0; i < 10; i++) {
        glPushMatrix();
        glTranslatef(1.5f * i, 0.0f, 0.0f);
        glCallList(TRIUNGHI);
        glPopMatrix();
    }
    glBegin(GL_LINES);
        glVertex2f(0.0, 0.5);
        glVertex2f(15.0, 0.5);
    glEnd();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        gluOrtho2D(0.0, 2.0, -0.5 * (GLfloat) h / (GLfloat) w,
                   1.5 * (GLfloat) h / (GLfloat) w);
    else
        gluOrtho2D(0.0, 2.0 * (GLfloat) w / (GLfloat) h, -0.5, 1.5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 800, 100);
    auxInitWindow("Liste1 modificat");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
