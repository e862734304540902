// Correct variant of lab 7 app 4 as a C++ file: void main, <GL\glaux.h>, a grey sphere, the GL
// state changed in the key functions (culling cycle none/back/front, view from behind with
// GL_GEQUAL and a depth buffer cleared to 0), the cube as a function taking its half-size,
// the rotation angle stepped by 10 degrees in the idle function. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

int eliminare = 0;
bool spate = false;
float unghi = 0;

void fata(float r, float g, float b, float v[4][3])
{
    glColor3f(r, g, b);
    for (int i = 0; i < 4; i++) glVertex3fv(v[i]);
}

void cub(float a)
{
    float f[4][3] = {{-a, -a, a}, {a, -a, a}, {a, a, a}, {-a, a, a}};
    float s[4][3] = {{-a, -a, -a}, {-a, a, -a}, {a, a, -a}, {a, -a, -a}};
    float d[4][3] = {{a, -a, a}, {a, -a, -a}, {a, a, -a}, {a, a, a}};
    float st[4][3] = {{-a, -a, -a}, {-a, -a, a}, {-a, a, a}, {-a, a, -a}};
    float su[4][3] = {{-a, a, a}, {a, a, a}, {a, a, -a}, {-a, a, -a}};
    float j[4][3] = {{-a, -a, -a}, {a, -a, -a}, {a, -a, a}, {-a, -a, a}};
    glBegin(GL_QUADS);
    fata(1, 0, 0, f);
    fata(0, 1, 0, s);
    fata(0, 0, 1, d);
    fata(1, 1, 0, st);
    fata(1, 0, 1, su);
    fata(0, 1, 1, j);
    glEnd();
}

void CALLBACK tastaC()
{
    eliminare = (eliminare + 1) % 3;
    if (eliminare == 0) glDisable(GL_CULL_FACE);
    else {
        glEnable(GL_CULL_FACE);
        glCullFace(eliminare == 1 ? GL_BACK : GL_FRONT);
    }
}

void CALLBACK tastaV()
{
    spate = !spate;
    glDepthFunc(spate ? GL_GEQUAL : GL_LESS);
    glClearDepth(spate ? 0.0 : 1.0);
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(30, 1, 0, 0);
    glRotatef(-40, 0, 1, 0);
    glRotatef(unghi, 1, 1, 1);
    cub(0.5f);
    glColor3f(0.5f, 0.5f, 0.5f);
    auxSolidSphere(0.6);
    auxSwapBuffers();
}

void CALLBACK idle()
{
    unghi += 10;
    display();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h) glOrtho(-1, 1, -1.0 * h / w, 1.0 * h / w, -10, 10);
    else glOrtho(-1.0 * w / h, 1.0 * w / h, -1, 1, -10, 10);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_DOUBLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(10, 10, 300, 300);
    auxInitWindow("Reuniune");
    glClearColor(1, 1, 1, 1);
    glEnable(GL_DEPTH_TEST);
    auxKeyFunc(AUX_c, tastaC);
    auxKeyFunc(AUX_v, tastaV);
    auxReshapeFunc(myReshape);
    auxIdleFunc(idle);
    auxMainLoop(display);
}
