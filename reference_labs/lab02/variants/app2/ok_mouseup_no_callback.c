/* Correct variant of lab 2 app 2: the handlers run on AUX_MOUSEUP (a click still turns the
 * square once), callbacks declared without CALLBACK, a step of 90 degrees, GL_POLYGON, the
 * rotation angle kept in [0, 360). Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLfloat x = 0, alfa = 0;

void MutaStanga(void) { x = x - 10; }
void MutaDreapta(void) { x = x + 10; }

void rot_z_up(AUX_EVENTREC *event)
{
    alfa = alfa + 90;
    if (alfa >= 360) alfa -= 360;
}

void rot_z_down(AUX_EVENTREC *event)
{
    alfa = alfa - 90;
    if (alfa < 0) alfa += 360;
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(x, 0.0, 0.0);
    glRotatef(alfa, 0, 0, 1);
    glBegin(GL_POLYGON);
        glColor3f(1.0, 0.0, 0.0);
        glVertex2f(20.0, 20.0);
        glVertex2f(100.0, 20.0);
        glVertex2f(100.0, 100.0);
        glVertex2f(20.0, 100.0);
    glEnd();
    glFlush();
}

void myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-160.0, 160.0, -160.0 * (GLfloat)h / (GLfloat)w,
                160.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 200);
    auxInitWindow("Un patrat");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    auxKeyFunc(AUX_LEFT, MutaStanga);
    auxKeyFunc(AUX_RIGHT, MutaDreapta);
    auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEUP, rot_z_up);
    auxMouseFunc(AUX_RIGHTBUTTON, AUX_MOUSEUP, rot_z_down);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
