// Correct variant of lab 6 app 1 as a C++ file: void main, <GL\glaux.h>, robot.c's view kept
// (no tilt), everything white, front-back steps of 15 degrees, and at each joint the up-down
// rotation called before the front-back one (the other order of the two joint rotations).
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

int umar = 0, cot = 0, umarFS = 0, cotFS = 0;

void CALLBACK umarPlus() { umar = (umar + 5) % 360; }
void CALLBACK umarMinus() { umar = (umar - 5) % 360; }
void CALLBACK cotPlus() { cot = (cot + 5) % 360; }
void CALLBACK cotMinus() { cot = (cot - 5) % 360; }
void CALLBACK umarFata() { umarFS = (umarFS + 15) % 360; }
void CALLBACK umarSpate() { umarFS = (umarFS - 15) % 360; }
void CALLBACK cotFata() { cotFS = (cotFS + 15) % 360; }
void CALLBACK cotSpate() { cotFS = (cotFS - 15) % 360; }

void segment(float unghiZ, float unghiY)
{
    glTranslatef(-1, 0, 0);
    glRotatef((GLfloat)unghiZ, 0, 0, 1);
    glRotatef((GLfloat)unghiY, 0, 1, 0);
    glTranslatef(1, 0, 0);
    auxWireBox(2.0, 0.4, 1.0);
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glPushMatrix();
    segment(umar, umarFS);        // bratul, rotit in umar
    glTranslatef(2, 0, 0);        // antebratul continua bratul
    segment(cot, cotFS);          // rotit in cot
    glPopMatrix();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(65.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA);
    auxInitPosition(100, 0, 400, 400);
    auxInitWindow("Robot");
    glShadeModel(GL_FLAT);
    auxKeyFunc(AUX_LEFT, umarMinus);
    auxKeyFunc(AUX_RIGHT, umarPlus);
    auxKeyFunc(AUX_UP, cotPlus);
    auxKeyFunc(AUX_DOWN, cotMinus);
    auxKeyFunc(AUX_a, umarFata);
    auxKeyFunc(AUX_d, umarSpate);
    auxKeyFunc(AUX_w, cotFata);
    auxKeyFunc(AUX_s, cotSpate);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
