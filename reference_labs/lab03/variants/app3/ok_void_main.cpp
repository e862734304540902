// Correct variant of lab 3 app 3 as a C++ file: void main, <GL\glaux.h>, the apex down on -y,
// the base closed with a GL_POLYGON, 72 points, tilted towards the viewer, no depth test
// (the base is drawn first). Must get full marks.
#include <windows.h>
#include <math.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

const double PI = 3.14159265358979;
const int N = 72;

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(-30, 1, 0, 0);
    glColor3f(0.2f, 0.6f, 0.2f);
    glBegin(GL_POLYGON);
    for (int i = 0; i < N; i++)
        glVertex3d(70 * cos(2 * PI * i / N), 60, 70 * sin(2 * PI * i / N));
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0.8f, 0.1f, 0.1f);
    glVertex3d(0, -100, 0);
    for (int i = 0; i <= N; i++) {
        glColor3d(0.5 + 0.5 * cos(2 * PI * i / N), 0.1, 0.1);
        glVertex3d(70 * cos(2 * PI * i / N), 60, 70 * sin(2 * PI * i / N));
    }
    glEnd();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double r = (double)w / h;
    if (r <= 1)
        glOrtho(-160, 160, -160 / r, 160 / r, -300, 300);
    else
        glOrtho(-160 * r, 160 * r, -160, 160, -300, 300);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Con");
    glClearColor(1, 1, 1, 1);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
