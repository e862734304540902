/* Buggy variant of lab 2 app 3 (isotropic): the w > h branch scales the height by h/w as the
 * w <= h branch does, so a wide window is not isotropic. Must lose square_stays_square_wide. */
/*
 * Programul afiseaza un patrat pe care il translateaza
 * pe axa x la apasarea sagetilor stanga, dreapta
 * si o sfera wireframe; varianta: izotrop (Aplicatia 3)
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

void myinit(void);
void CALLBACK display(void);
void CALLBACK myReshape(GLsizei w, GLsizei h);
void CALLBACK MutaStanga(void);
void CALLBACK MutaDreapta(void);

static GLfloat x = 0;

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
}

void CALLBACK MutaStanga(void)
{
    x = x - 10;
}

void CALLBACK MutaDreapta(void)
{
    x = x + 10;
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);

    glLoadIdentity();
    glTranslatef(x, 0.0, 0.0);

    glBegin(GL_QUADS);
        glColor3f(1.0, 0.0, 0.0);
        glVertex2f(20.0, 20.0);
        glVertex2f(100.0, 20.0);
        glVertex2f(100.0, 100.0);
        glVertex2f(20.0, 100.0);
    glEnd();

    glColor3f(0.0, 0.0, 1.0);
    auxWireSphere(50.0);

    glFlush();
}

/*
void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-160.0, 160.0, -160.0, 160.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}
*/

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-160.0, 160.0, -160.0 * (GLfloat)h / (GLfloat)w,
                160.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-160.0, 160.0, -160.0 * (GLfloat)h / (GLfloat)w,
                160.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 200);
    auxInitWindow("Un patrat");
    myinit();
    auxKeyFunc(AUX_LEFT, MutaStanga);
    auxKeyFunc(AUX_RIGHT, MutaDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
