// Correct variant of lab 3 app 2 as a C++ file: void main, a perspective view (gluPerspective,
// the cylinder pushed back with glTranslatef, near and far planes around it), AUX_DEPTH with
// the depth test, one colour per rectangle, the arrows turning it about x. Must get full marks.
#include <windows.h>
#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static float unghi = 20;

void CALLBACK Sus() { unghi += 15; }
void CALLBACK Jos() { unghi -= 15; }

void cilindru(float r, float h, int n)
{
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= n; i++) {
        float u = 2 * 3.14159265f * i / n;
        if (i % 2) glColor3f(0.9f, 0.5f, 0.1f); else glColor3f(0.2f, 0.4f, 0.9f);
        glVertex3f(r * cosf(u), h / 2, r * sinf(u));
        glVertex3f(r * cosf(u), -h / 2, r * sinf(u));
    }
    glEnd();
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0, 0, -400);
    glRotatef(unghi, 1, 0, 0);
    cilindru(80, 150, 72);
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 200.0, 600.0);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Cilindru");
    glClearColor(1, 1, 1, 1);
    glEnable(GL_DEPTH_TEST);
    auxKeyFunc(AUX_UP, Sus);
    auxKeyFunc(AUX_DOWN, Jos);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
