// Correct variant of lab 5 app 1 as a C++ file: void main, <GL\glaux.h>, other control points
// (P2, P and P4 still on one line: G1), each segment drawn with glMapGrid1f and glEvalMesh1
// instead of a glEvalCoord1f loop, no control points shown, a wider line. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

GLfloat s1[4][3] = {{-4, 0, 0}, {-2.5f, 2.5f, 0}, {-1.2f, 2.5f, 0}, {0, 0, 0}};
GLfloat s2[4][3] = {{0, 0, 0}, {1.2f, -2.5f, 0}, {2.5f, -2.5f, 0}, {4, 0, 0}};

void segment(GLfloat p[4][3])
{
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &p[0][0]);
    glMapGrid1f(40, 0, 1);
    glEvalMesh1(GL_LINE, 0, 40);
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.2f, 1.0f, 0.2f);
    glLineWidth(2);
    segment(s1);
    segment(s2);
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-5, 5, -5.0 * h / w, 5.0 * h / w, -5, 5);
    else
        glOrtho(-5.0 * w / h, 5.0 * w / h, -5, 5, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(20, 20, 500, 500);
    auxInitWindow("Sinusoida");
    glClearColor(0, 0, 0, 1);
    glEnable(GL_MAP1_VERTEX_3);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
