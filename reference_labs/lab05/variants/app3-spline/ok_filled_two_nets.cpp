// Correct variant of lab 5 app 3 (spline) as a C++ file: void main, <GL\glaux.h>, two control
// nets (the lower haystack its own, flatter one), GLU_FILL with the depth test so the egg is
// solid, in two flat colours, the knots written out per direction. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

GLfloat sus[4][4][3], jos[4][4][3];
GLfloat nodU[8] = {0, 0, 0, 0, 1, 1, 1, 1};
GLfloat nodV[8] = {0, 0, 0, 0, 1, 1, 1, 1};
GLUnurbsObj *nurbs;

void capita(GLfloat p[4][4][3], float inaltime)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            p[i][j][0] = -1.5f + j;
            p[i][j][1] = -1.5f + i;
            p[i][j][2] = (i == 1 || i == 2) && (j == 1 || j == 2) ? inaltime : 0.0f;
        }
    for (int k = 1; k < 3; k++) {
        p[k][0][0] = -2.3f; p[k][3][0] = 2.3f;
        p[0][k][1] = -2.3f; p[3][k][1] = 2.3f;
    }
}

void suprafata(GLfloat p[4][4][3])
{
    gluBeginSurface(nurbs);
    gluNurbsSurface(nurbs, 8, nodU, 8, nodV, 12, 3, &p[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nurbs);
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(-70, 1, 0, 0);
    glColor3f(0.9f, 0.8f, 0.6f);
    suprafata(sus);
    glColor3f(0.7f, 0.5f, 0.3f);
    suprafata(jos);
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
    capita(sus, 2.5f);
    capita(jos, -1.4f);
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 400, 400);
    auxInitWindow("Ou spline");
    glClearColor(0, 0, 0.2f, 1);
    glEnable(GL_DEPTH_TEST);
    nurbs = gluNewNurbsRenderer();
    gluNurbsProperty(nurbs, GLU_DISPLAY_MODE, GLU_FILL);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
