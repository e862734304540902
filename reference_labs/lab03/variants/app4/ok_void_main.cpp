// Correct variant of lab 3 app 4 as a C++ file: void main, the 4 corners of the circle taken
// into an array first, lids drawn with GL_POLYGON, other colours, the arrows turning it.
// Must get full marks.
#include <windows.h>
#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

float colt[5][2];
float unghi = 35;

void CALLBACK Stanga() { unghi -= 10; }
void CALLBACK Dreapta() { unghi += 10; }

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(30, 1, 0, 0);
    glRotatef(unghi, 0, 1, 0);
    glColor3f(0.8f, 0.7f, 0.2f);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 5; i++) {
        glVertex3f(colt[i][0], 40, colt[i][1]);
        glVertex3f(colt[i][0], -40, colt[i][1]);
    }
    glEnd();
    glColor3f(0.5f, 0.3f, 0.1f);
    glBegin(GL_POLYGON);
    for (int i = 0; i < 4; i++) glVertex3f(colt[i][0], 40, colt[i][1]);
    glEnd();
    glBegin(GL_POLYGON);
    for (int i = 0; i < 4; i++) glVertex3f(colt[i][0], -40, colt[i][1]);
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
        glOrtho(-160, 160, -160.0 * h / w, 160.0 * h / w, -200, 200);
    else
        glOrtho(-160.0 * w / h, 160.0 * w / h, -160, 160, -200, 200);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    for (int k = 0; k < 5; k++) {
        double u = (45 + 90 * k) * 3.14159265 / 180;
        colt[k][0] = (float)(100 * cos(u));
        colt[k][1] = (float)(100 * sin(u));
    }
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Paralelipiped");
    glClearColor(1, 1, 1, 1);
    glEnable(GL_DEPTH_TEST);
    auxKeyFunc(AUX_LEFT, Stanga);
    auxKeyFunc(AUX_RIGHT, Dreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
