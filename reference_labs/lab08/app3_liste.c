/*
 * Laborator 8, Aplicatia 3: Liste1.c modificat astfel incat lista de display
 * sa nu mai modifice starea OpenGL din afara ei, ca in Liste2.c.
 * Definirea listei: glNewList(listName, GL_COMPILE) ... glEndList().
 * Apelarea listei: glCallList(listName).
 * In Liste1.c lista lasa culoarea rosie si translatia dupa ea: linia de la
 * sfarsit iese rosie si deplasata cu 15 unitati. Aici lista isi salveaza si isi
 * reface culoarea (glPushAttrib/glPopAttrib) si matricea (glPushMatrix/
 * glPopMatrix); translatia dintre triunghiuri se face in afara listei, iar
 * linia ramane verde, in pozitia ei.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLuint listName = 1;

void myinit(void)
{
    glNewList(listName, GL_COMPILE);          /* definirea listei */
        glPushAttrib(GL_CURRENT_BIT);         /* salveaza culoarea curenta */
        glPushMatrix();                       /* salveaza matricea */
        glColor3f(1.0, 0.0, 0.0);
        glBegin(GL_TRIANGLES);
            glVertex2f(0.0, 0.0);
            glVertex2f(1.0, 0.0);
            glVertex2f(0.0, 1.0);
        glEnd();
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
        glCallList(listName);                 /* apelarea listei */
        glTranslatef(1.5, 0.0, 0.0);          /* translatia, in afara listei */
    }
    glPopMatrix();
    drawLine();                               /* verde, nedeplasata */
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
    auxInitWindow("Liste de display");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
