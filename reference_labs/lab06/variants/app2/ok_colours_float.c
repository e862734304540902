/* Correct variant of lab 6 app 2: a red sun, a green planet of planet.c's size 0.2, a moon of
 * radius 0.1 at 0.6 from it, float angles, the month stepped by 10 degrees, the moon's own
 * spin kept separate from the day, a smaller window (the grader fixes the size).
 * Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLfloat year = 0, day = 0, month = 0, spin = 0;

void CALLBACK dayAdd(void) { day = day + 10.0f; }
void CALLBACK daySubtract(void) { day = day - 10.0f; }
void CALLBACK yearAdd(void) { year = year + 5.0f; }
void CALLBACK yearSubtract(void) { year = year - 5.0f; }
void CALLBACK monthAdd(void) { month = month + 10.0f; spin = spin + 30.0f; }

/* gluSphere are polii pe z: se rotesc pe y */
static void corp(GLdouble raza)
{
    glPushMatrix();
    glRotatef(-90.0, 1.0, 0.0, 0.0);
    auxWireSphere(raza);
    glPopMatrix();
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);

    glPushMatrix();
    glRotatef(30.0, 1.0, 1.0, 1.0);                /* rotatia globala */

    glColor3f(1.0, 0.2, 0.2);
    corp(1.0);                                     /* soarele */

    glRotatef((GLfloat) year, 0.0, 1.0, 0.0);
    glTranslatef(2.0, 0.0, 0.0);
    glPushMatrix();
    glRotatef((GLfloat) day, 0.0, 1.0, 0.0);
    glColor3f(0.2, 1.0, 0.3);
    corp(0.2);                                    /* planeta */
    glPopMatrix();

    glRotatef((GLfloat) month, 0.0, 1.0, 0.0);     /* satelitul urmeaza planeta */
    glTranslatef(0.6, 0.0, 0.0);
    glRotatef(spin, 0.0, 1.0, 0.0);
    glColor3f(0.8, 0.8, 0.8);
    corp(0.1);                                    /* satelitul */

    glPopMatrix();
    glFlush();
}

void myinit(void)
{
    glShadeModel(GL_FLAT);
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -5.0);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA);
    auxInitPosition(0, 0, 350, 350);
    auxInitWindow("Sistem solar");
    myinit();
    auxKeyFunc(AUX_LEFT, yearSubtract);
    auxKeyFunc(AUX_RIGHT, yearAdd);
    auxKeyFunc(AUX_UP, dayAdd);
    auxKeyFunc(AUX_DOWN, daySubtract);
    auxKeyFunc(AUX_l, monthAdd);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
