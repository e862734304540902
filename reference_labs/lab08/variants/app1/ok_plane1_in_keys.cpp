// Correct variant of lab 8 app 1 as a C++ file: void main, <GL\glaux.h>, GL_CLIP_PLANE1 instead
// of GL_CLIP_PLANE0, the plane given in the key functions (the modelview matrix is the identity
// there, and the plane y = 0 is the same in eye coordinates) with coefficients scaled by 2.
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

void seteazaPlan(double semn)
{
    GLdouble ecuatie[4] = {0.0, 2.0 * semn, 0.0, 0.0};
    glClipPlane(GL_CLIP_PLANE1, ecuatie);
    glEnable(GL_CLIP_PLANE1);
}

void CALLBACK sus() { seteazaPlan(1.0); }
void CALLBACK jos() { seteazaPlan(-1.0); }

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glPushMatrix();
    glTranslatef(0, 0, -5);
    glRotatef(90, 1, 0, 0);
    auxWireSphere(1.0);
    glPopMatrix();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(100, 100, 500, 500);
    auxInitWindow("Calote");
    glShadeModel(GL_FLAT);
    seteazaPlan(1.0);
    auxKeyFunc(AUX_s, sus);
    auxKeyFunc(AUX_i, jos);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
