/* Correct variant of lab 2 app 2, written differently from the reference: a step of 5 degrees,
 * glRotatef called before glTranslatef (the square turns about the window's centre even after
 * the arrows moved it), other names, another window position. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLfloat dx = 0;
static GLfloat unghi = 0;

void CALLBACK Stanga(void) { dx -= 10; }
void CALLBACK Dreapta(void) { dx += 10; }

void CALLBACK rot_z_up(AUX_EVENTREC *event)
{
    unghi += 5;
}

void CALLBACK rot_z_down(AUX_EVENTREC *event)
{
    unghi -= 5;
}

void CALLBACK deseneaza(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(unghi, 0.0, 0.0, 1.0);
    glTranslatef(dx, 0.0, 0.0);
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    glVertex2f(20.0, 20.0);
    glVertex2f(100.0, 20.0);
    glVertex2f(100.0, 100.0);
    glVertex2f(20.0, 100.0);
    glEnd();
    glFlush();
}

void CALLBACK redimensionare(GLsizei w, GLsizei h)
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
    auxInitPosition(100, 150, 300, 200);
    auxInitWindow("Patrat rotit");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    auxKeyFunc(AUX_LEFT, Stanga);
    auxKeyFunc(AUX_RIGHT, Dreapta);
    auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEDOWN, rot_z_up);
    auxMouseFunc(AUX_RIGHTBUTTON, AUX_MOUSEDOWN, rot_z_down);
    auxReshapeFunc(redimensionare);
    auxMainLoop(deseneaza);
    return 0;
}
