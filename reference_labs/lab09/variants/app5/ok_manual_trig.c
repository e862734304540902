/* Correct variant of lab 9 app 5, written differently from the reference: the source's position
 * is computed with sin/cos instead of glRotated, the little cube is translated there, the source
 * turns the other way (-30 degrees per click), w is kept in its own variable, other names.
 * Must get full marks. */
#include "glos.h"

#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

#define PI 3.14159265358979
static double unghi = 0.0;
static GLfloat w = 1.0f;

void CALLBACK RotesteSursa(AUX_EVENTREC *ev)
{
    unghi -= 30.0;
}

void CALLBACK SchimbaSursa(AUX_EVENTREC *ev)
{
    w = (w == 1.0f) ? 0.0f : 1.0f;
}

void myinit(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

void CALLBACK display(void)
{
    GLfloat x = (GLfloat) (1.5 * sin(unghi * PI / 180.0));
    GLfloat z = (GLfloat) (1.5 * cos(unghi * PI / 180.0));
    GLfloat poz[4];

    poz[0] = x; poz[1] = 0.0f; poz[2] = z; poz[3] = w;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, poz);

    glPushMatrix();
    glTranslatef(x, 0.0f, z);
    glRotated(unghi, 0.0, 1.0, 0.0);
    glDisable(GL_LIGHTING);
    glColor3f(0.0f, 1.0f, 1.0f);
    auxWireCube(0.1);
    glEnable(GL_LIGHTING);
    glPopMatrix();

    auxSolidTorus(0.275, 0.85);
    glPopMatrix();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (h == 0) h = 1;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(100, 100, 500, 500);
    auxInitWindow("Sursa in jurul axei y");
    myinit();
    auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEDOWN, RotesteSursa);
    auxMouseFunc(AUX_RIGHTBUTTON, AUX_MOUSEDOWN, SchimbaSursa);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
