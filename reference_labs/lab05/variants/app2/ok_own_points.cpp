// Correct variant of lab 5 app 2 as a C++ file: void main, <GL\glaux.h>, an e of its own
// design (11 control points, a rounder bowl), the knots computed from the manual's rule
// (t zeros, 1, 2, ..., the maximum t times), GLU_SAMPLING_TOLERANCE 5, no control points drawn.
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

const int N = 11, T = 4;            // puncte de control, ordinul
GLfloat pc[N][3] = {
    {-2.4f, 0.1f, 0}, {0, 0.1f, 0}, {2.4f, 0.1f, 0}, {2.6f, 1.8f, 0}, {1.2f, 3.0f, 0},
    {-1.2f, 3.0f, 0}, {-2.8f, 1.6f, 0}, {-2.9f, -1.4f, 0}, {-1.2f, -3.1f, 0}, {1.4f, -3.0f, 0},
    {2.7f, -1.9f, 0}};
GLfloat noduri[N + T];
GLUnurbsObj *nurbs;

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.6f, 0, 0.6f);
    glLineWidth(3);
    gluBeginCurve(nurbs);
    gluNurbsCurve(nurbs, N + T, noduri, 3, &pc[0][0], T, GL_MAP1_VERTEX_3);
    gluEndCurve(nurbs);
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h) glOrtho(-5, 5, -5.0 * h / w, 5.0 * h / w, -5, 5);
    else glOrtho(-5.0 * w / h, 5.0 * w / h, -5, 5, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void main()
{
    // valorile nodale: r_j = 0 pentru j < t, j - t + 1 pentru t <= j <= n, n - t + 2 pentru j > n
    const int n = N - 1;
    for (int j = 0; j < N + T; j++)
        noduri[j] = (GLfloat)(j < T ? 0 : (j <= n ? j - T + 1 : n - T + 2));
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Litera e");
    glClearColor(1, 1, 1, 1);
    nurbs = gluNewNurbsRenderer();
    gluNurbsProperty(nurbs, GLU_SAMPLING_TOLERANCE, 5.0);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
