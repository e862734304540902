// Correct variant of lab 3 app 1 as a C++ file: void main, <GL\glaux.h>, the 360 points
// computed once into an array and drawn with glVertex2fv, an enum array of primitives, black,
// point size 3, another window position. Must get full marks.
#include <windows.h>
#include <math.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

const int N = 360;
GLfloat puncte[N][2];
GLenum moduri[] = {GL_POINTS, GL_LINE_LOOP, GL_POLYGON};
int mod = 0;

void CALLBACK Spatiu() { mod = (mod + 1) % 3; }

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glColor3f(0, 0, 0);
    glBegin(moduri[mod]);
    for (int i = 0; i < N; i++) glVertex2fv(puncte[i]);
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
        glOrtho(-160, 160, -160 / r, 160 / r, -10, 10);
    else
        glOrtho(-160 * r, 160 * r, -160, 160, -10, 10);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    for (int i = 0; i < N; i++) {
        double u = i * 3.14159265 / 180;
        puncte[i][0] = (GLfloat)(90 * cos(u));
        puncte[i][1] = (GLfloat)(90 * sin(u));
    }
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(100, 100, 500, 500);
    auxInitWindow("Cerc");
    glClearColor(1, 1, 1, 1);
    glPointSize(3);
    auxKeyFunc(AUX_SPACE, Spatiu);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
