/* Buggy variant of lab 9 app 5: the rotation is applied to the torus instead of to the source:
 * the torus turns about y, the light stays in front of it. Must lose about_y. */
/*
 * Laborator 9, Aplicatia 5 (si 5'): sursa de lumina se roteste in jurul
 * axei y (butonul stang: +30 de grade). Butonul drept comuta intre sursa
 * pozitionala (w = 1) si sursa directionala (w = 0).
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int spin = 0;
static int pozitionala = 1;

void CALLBACK movelight(AUX_EVENTREC *event)
{
    spin = (spin + 30) % 360;
}

void CALLBACK schimbaTipul(AUX_EVENTREC *event)
{
    pozitionala = !pozitionala;
}

void myinit(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    glDepthFunc(GL_LESS);
    glEnable(GL_DEPTH_TEST);
}

void CALLBACK display(void)
{
    GLfloat position[] = { 0.0, 0.0, 1.5, 1.0 };

    position[3] = pozitionala ? 1.0 : 0.0;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(0.0, 0.0, -5.0);

    glPushMatrix();
    glLightfv(GL_LIGHT0, GL_POSITION, position);

    glTranslated(0.0, 0.0, 1.5);
    glDisable(GL_LIGHTING);
    glColor3f(0.0, 1.0, 1.0);
    auxWireCube(0.1);
    glEnable(GL_LIGHTING);
    glPopMatrix();

    glRotated((GLdouble) spin, 0.0, 1.0, 0.0);
    auxSolidTorus(0.275, 0.85);

    glPopMatrix();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Sursa rotita in jurul axei y");
    myinit();
    auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEDOWN, movelight);
    auxMouseFunc(AUX_RIGHTBUTTON, AUX_MOUSEDOWN, schimbaTipul);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
