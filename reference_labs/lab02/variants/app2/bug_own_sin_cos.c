/* Buggy variant of lab 2 app 2: the square turns the right way, but the program rotates its
 * vertices itself with sin/cos instead of calling glRotatef as the task asks.
 * Must lose uses_glrotatef. */
#include "glos.h"

#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLfloat x = 0;
static GLfloat alfa = 0;

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
}

void CALLBACK MutaStanga(void) { x = x - 10; }
void CALLBACK MutaDreapta(void) { x = x + 10; }
void CALLBACK rot_z_up(AUX_EVENTREC *event) { alfa = alfa + 15; }
void CALLBACK rot_z_down(AUX_EVENTREC *event) { alfa = alfa - 15; }

static void varf(double px, double py)
{
    double u = alfa * 3.14159265 / 180.0;
    glVertex2f((GLfloat)(px * cos(u) - py * sin(u)), (GLfloat)(px * sin(u) + py * cos(u)));
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(x, 0.0, 0.0);
    glBegin(GL_QUADS);
        glColor3f(1.0, 0.0, 0.0);
        varf(20.0, 20.0);
        varf(100.0, 20.0);
        varf(100.0, 100.0);
        varf(20.0, 100.0);
    glEnd();
    glFlush();
}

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
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -10.0, 10.0);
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
    auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEDOWN, rot_z_up);
    auxMouseFunc(AUX_RIGHTBUTTON, AUX_MOUSEDOWN, rot_z_down);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
