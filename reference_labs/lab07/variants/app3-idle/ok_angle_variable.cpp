// Correct variant of lab 7 app 3 (variant 1) as a C++ file: void main, <GL\glaux.h>, single
// buffer with glFlush, the idle function increases an angle by 15 degrees that display applies
// after glLoadIdentity and the view of cub.c; the cube function takes its half-size; each face
// starts from another vertex (same orientation). Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

float unghi = 0;

void fata(float r, float g, float b, const float v[4][3])
{
    glColor3f(r, g, b);
    for (int i = 0; i < 4; i++) glVertex3fv(v[i]);
}

void cub(float a)
{
    const float fataF[4][3] = {{a, -a, a}, {a, a, a}, {-a, a, a}, {-a, -a, a}};
    const float spate[4][3] = {{-a, a, -a}, {a, a, -a}, {a, -a, -a}, {-a, -a, -a}};
    const float dreapta[4][3] = {{a, -a, -a}, {a, a, -a}, {a, a, a}, {a, -a, a}};
    const float stanga[4][3] = {{-a, -a, a}, {-a, a, a}, {-a, a, -a}, {-a, -a, -a}};
    const float sus[4][3] = {{a, a, a}, {a, a, -a}, {-a, a, -a}, {-a, a, a}};
    const float jos[4][3] = {{a, -a, -a}, {a, -a, a}, {-a, -a, a}, {-a, -a, -a}};
    glBegin(GL_QUADS);
    fata(1, 0, 0, fataF);
    fata(0, 1, 0, spate);
    fata(0, 0, 1, dreapta);
    fata(1, 1, 0, stanga);
    fata(1, 0, 1, sus);
    fata(0, 1, 1, jos);
    glEnd();
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(30.0, 1.0, 0.0, 0.0);
    glRotatef(-40.0, 0.0, 1.0, 0.0);
    glRotatef(unghi, 1, 1, 1);
    cub(0.5f);
    glFlush();
}

void CALLBACK rotire()
{
    unghi += 15;
    if (unghi >= 360) unghi -= 360;
    display();
    Sleep(100);
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-1.0, 1.0, -1.0 * h / w, 1.0 * h / w, -10.0, 10.0);
    else
        glOrtho(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(50, 50, 300, 300);
    auxInitWindow("Cub animat");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    auxReshapeFunc(myReshape);
    auxIdleFunc(rotire);
    auxMainLoop(display);
}
