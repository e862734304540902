// Correct variant of lab 7 app 3 (variant 2) as a C++ file: void main, <GL\glaux.h>, the loop
// turns the cube by 2 degrees a frame over 360 frames with Sleep(50), sets cub.c's view itself
// at each frame (glLoadIdentity and the two rotations), and ends each frame with glFinish.
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

void fata(float r, float g, float b, const float v[4][3])
{
    glColor3f(r, g, b);
    for (int i = 0; i < 4; i++) glVertex3fv(v[i]);
}

void cub()
{
    const float a = 0.5f;
    const float f[4][3] = {{-a, -a, a}, {a, -a, a}, {a, a, a}, {-a, a, a}};
    const float s[4][3] = {{-a, -a, -a}, {-a, a, -a}, {a, a, -a}, {a, -a, -a}};
    const float d[4][3] = {{a, -a, a}, {a, -a, -a}, {a, a, -a}, {a, a, a}};
    const float st[4][3] = {{-a, -a, -a}, {-a, -a, a}, {-a, a, a}, {-a, a, -a}};
    const float su[4][3] = {{-a, a, a}, {a, a, a}, {a, a, -a}, {-a, a, -a}};
    const float j[4][3] = {{-a, -a, -a}, {a, -a, -a}, {a, -a, a}, {-a, -a, a}};
    glBegin(GL_QUADS);
    fata(1, 0, 0, f);
    fata(0, 1, 0, s);
    fata(0, 0, 1, d);
    fata(1, 1, 0, st);
    fata(1, 0, 1, su);
    fata(0, 1, 1, j);
    glEnd();
}

void CALLBACK display()
{
    for (int pas = 0; pas < 360; pas++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glLoadIdentity();
        glRotatef(30.0f, 1, 0, 0);
        glRotatef(-40.0f, 0, 1, 0);
        glRotatef(2.0f * pas, 1, 1, 1);
        cub();
        glFinish();
        Sleep(50);
    }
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
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(40, 40, 300, 300);
    auxInitWindow("Cub - Sleep");
    glClearColor(1, 1, 1, 1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
