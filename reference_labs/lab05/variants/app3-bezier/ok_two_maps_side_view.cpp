// Correct variant of lab 5 app 3 (Bezier) as a C++ file: void main, <GL\glaux.h>, two control
// nets (the lower haystack has its own, lower points) each loaded with its own glMap2f right
// before its glEvalMesh2, a 20 x 20 grid, seen from the side (the egg's axis vertical on the
// screen), no keys. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

GLfloat sus[4][4][3], jos[4][4][3];

void capita(GLfloat p[4][4][3], float inaltime)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            p[i][j][0] = -1.5f + j;
            p[i][j][1] = -1.5f + i;
            p[i][j][2] = (i == 1 || i == 2) && (j == 1 || j == 2) ? inaltime : 0.0f;
        }
    for (int k = 1; k < 3; k++) {
        p[k][0][0] = -2.2f; p[k][3][0] = 2.2f;
        p[0][k][1] = -2.2f; p[3][k][1] = 2.2f;
    }
}

void deseneaza(GLfloat p[4][4][3])
{
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &p[0][0][0]);
    glEvalMesh2(GL_LINE, 0, 20, 0, 20);
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glPushMatrix();
    glRotatef(-90, 1, 0, 0);     // axa oului (z) verticala pe ecran
    glColor3f(1, 1, 1);
    deseneaza(sus);
    glColor3f(0.4f, 0.8f, 1);
    deseneaza(jos);
    glPopMatrix();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h) glOrtho(-4, 4, -4.0 * h / w, 4.0 * h / w, -10, 10);
    else glOrtho(-4.0 * w / h, 4.0 * w / h, -4, 4, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void main()
{
    capita(sus, 2.6f);
    capita(jos, -1.6f);
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 400, 400);
    auxInitWindow("Ou Bezier");
    glClearColor(0, 0, 0, 1);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(20, 0, 1, 20, 0, 1);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
