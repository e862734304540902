/*
 * Liste2.c
 * Aceeasi lista de display, dar lista isi salveaza si isi reface starea
 * (glPushAttrib/glPopAttrib pentru culoare, glPushMatrix/glPopMatrix pentru
 * matrice): starea modificata in lista nu afecteaza exteriorul listei.
 * Translatia dintre triunghiuri se face in afara listei, iar linia ramane verde.
 */
/* Reconstruction from the manual's description of lab 8 (see README). */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLuint listName = 1;

void myinit(void)
{
    glNewList(listName, GL_COMPILE);
        glPushAttrib(GL_CURRENT_BIT);
        glPushMatrix();
        glColor3f(1.0, 0.0, 0.0);
        glBegin(GL_TRIANGLES);
            glVertex2f(0.0, 0.0);
            glVertex2f(1.0, 0.0);
            glVertex2f(0.0, 1.0);
        glEnd();
        glTranslatef(1.5, 0.0, 0.0);
        glPopMatrix();
        glPopAttrib();
    glEndList();
    glShadeModel(GL_FLAT);
}

void drawLine(void)
{
    glBegin(GL_LINES);
        glVertex2f(0.0, 0.5);
        glVertex2f(15.0, 0.5);
    glEnd();
}

void CALLBACK display(void)
{
    GLuint i;

    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.0, 1.0, 0.0);
    glPushMatrix();
    for (i = 0; i < 10; i++) {
        glCallList(listName);
        glTranslatef(1.5, 0.0, 0.0);
    }
    glPopMatrix();
    drawLine();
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
    auxInitPosition(0, 0, 400, 50);
    auxInitWindow("Liste de display 2");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
