/* Correct variant of lab 11 app 2, written differently from the reference: the colours given with
 * glColor4f through GL_COLOR_MATERIAL (the alpha of the diffuse colour makes the cube
 * transparent), a bigger sphere, a magenta cube at alpha 0.35, blending enabled once in myinit and
 * left on (an opaque object with alpha 1 is not changed by it). Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

int spate = 0;

void CALLBACK Clic(AUX_EVENTREC *e)
{
    spate = 1 - spate;
}

void myinit(void)
{
    GLfloat pozitie[] = { -0.5, 1.0, 1.0, 0.0 };

    glLightfv(GL_LIGHT0, GL_POSITION, pozitie);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(spate ? 180.0 : 0.0, 0.0, 1.0, 0.0);

    glColor4f(0.2, 0.4, 1.0, 1.0);
    glPushMatrix();
    glTranslatef(0.0, 0.0, -1.2);
    auxSolidSphere(1.0);
    glPopMatrix();

    glDepthMask(GL_FALSE);
    glColor4f(1.0, 0.2, 0.8, 0.35);
    glPushMatrix();
    glTranslatef(0.0, 0.0, 1.0);
    glRotatef(25.0, 1.0, 0.0, 0.0);
    glRotatef(25.0, 0.0, 1.0, 0.0);
    auxSolidCube(1.4);
    glPopMatrix();
    glDepthMask(GL_TRUE);

    glPopMatrix();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -7.0);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(50, 50, 400, 400);
    auxInitWindow("Sfera si cub transparent");
    myinit();
    auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEDOWN, Clic);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
