// Correct variant of lab 6 app 2 as a C++ file: void main, <GL\glaux.h>, planet.c's white bodies
// and sizes, the global rotation put once into the modelview matrix in myReshape (after the
// viewing translation, so it still turns the whole scene), the poles brought to y with +90
// degrees about x, a moon of radius 0.05 at 0.4 from the planet stepped by 15 degrees.
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

int an = 0, zi = 0, luna = 0;

void CALLBACK ziPlus() { zi = (zi + 10) % 360; }
void CALLBACK ziMinus() { zi = (zi - 10) % 360; }
void CALLBACK anPlus() { an = (an + 5) % 360; }
void CALLBACK anMinus() { an = (an - 5) % 360; }
void CALLBACK lunaPlus() { luna = (luna + 15) % 360; }

void corp(double r)
{
    glPushMatrix();
    glRotatef(90, 1, 0, 0);   // polii pe y
    auxWireSphere(r);
    glPopMatrix();
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glPushMatrix();
    corp(1.0);
    glRotatef((GLfloat)an, 0, 1, 0);
    glTranslatef(2, 0, 0);
    glPushMatrix();
    glRotatef((GLfloat)zi, 0, 1, 0);
    corp(0.2);
    glPopMatrix();
    glRotatef((GLfloat)luna, 0, 1, 0);
    glTranslatef(0.4f, 0, 0);
    glRotatef((GLfloat)zi, 0, 1, 0);
    corp(0.05);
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
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    glRotatef(30, 1, 1, 1);   // rotatia globala
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Planeta si satelit");
    glShadeModel(GL_FLAT);
    auxKeyFunc(AUX_LEFT, anMinus);
    auxKeyFunc(AUX_RIGHT, anPlus);
    auxKeyFunc(AUX_UP, ziPlus);
    auxKeyFunc(AUX_DOWN, ziMinus);
    auxKeyFunc(AUX_l, lunaPlus);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
