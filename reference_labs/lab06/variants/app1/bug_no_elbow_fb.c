/* Buggy variant of lab 6 app 1: only the shoulder got its front-back rotation; the w and s
 * keys change a variable that display never uses. Must lose elbow_fb_moves. */
/*
 * Laborator 6, Aplicatia 1: bratul robotului cu rotatie sus-jos (axa z) si
 * fata-spate (axa y) in umar si in cot.
 * stanga/dreapta: umar sus-jos; sus/jos: cot sus-jos;
 * a/d: umar fata-spate; w/s: cot fata-spate.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int shoulder = 0, elbow = 0;
static int shoulderFS = 0, elbowFS = 0;   /* rotatiile fata-spate */

void CALLBACK elbowAdd(void) { elbow = (elbow + 5) % 360; }
void CALLBACK elbowSubtract(void) { elbow = (elbow - 5) % 360; }
void CALLBACK shoulderAdd(void) { shoulder = (shoulder + 5) % 360; }
void CALLBACK shoulderSubtract(void) { shoulder = (shoulder - 5) % 360; }
void CALLBACK shoulderFata(void) { shoulderFS = (shoulderFS + 10) % 360; }
void CALLBACK shoulderSpate(void) { shoulderFS = (shoulderFS - 10) % 360; }
void CALLBACK elbowFata(void) { elbowFS = (elbowFS + 10) % 360; }
void CALLBACK elbowSpate(void) { elbowFS = (elbowFS - 10) % 360; }

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 1.0, 1.0);

    glPushMatrix();
    /* ordinea logica: Tx(1), Ry(fata-spate), Rz(umar), Tx(-1) -> apelate invers */
    glTranslatef(-1.0, 0.0, 0.0);
    glRotatef((GLfloat) shoulderFS, 0.0, 1.0, 0.0);
    glRotatef((GLfloat) shoulder, 0.0, 0.0, 1.0);
    glTranslatef(1.0, 0.0, 0.0);
    glColor3f(1.0, 1.0, 1.0);
    auxWireBox(2.0, 0.4, 1.0);    /* bratul */

    glTranslatef(1.0, 0.0, 0.0);

    glRotatef((GLfloat) elbow, 0.0, 0.0, 1.0);
    glTranslatef(1.0, 0.0, 0.0);
    glColor3f(1.0, 1.0, 0.0);
    auxWireBox(2.0, 0.4, 1.0);    /* antebratul */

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
    gluPerspective(65.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -5.0);
    glRotatef(20.0, 1.0, 0.0, 0.0);   /* privit putin de sus: se vede fata-spate */
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA);
    auxInitPosition(0, 0, 400, 400);
    auxInitWindow("Robot");
    myinit();
    auxKeyFunc(AUX_LEFT, shoulderSubtract);
    auxKeyFunc(AUX_RIGHT, shoulderAdd);
    auxKeyFunc(AUX_UP, elbowAdd);
    auxKeyFunc(AUX_DOWN, elbowSubtract);
    auxKeyFunc(AUX_a, shoulderFata);
    auxKeyFunc(AUX_d, shoulderSpate);
    auxKeyFunc(AUX_w, elbowFata);
    auxKeyFunc(AUX_s, elbowSpate);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
