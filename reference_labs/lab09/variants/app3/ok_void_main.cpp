// Correct variant of lab 9 app 3 as a C++ file: void main, <GL\glaux.h>, the twelve materials of
// material.c in a table built by two loops (columns: specular and shininess, emission; rows:
// ambient reflection), drawn from the last row up; the keys flip one bool each in an array.
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

enum { AMBIENT, SPECULAR, EMISSION };
bool off[3] = { false, false, false };

void CALLBACK keyA() { off[AMBIENT] = !off[AMBIENT]; }
void CALLBACK keyS() { off[SPECULAR] = !off[SPECULAR]; }
void CALLBACK keyE() { off[EMISSION] = !off[EMISSION]; }

struct Mat {
    GLfloat ambient[4], specular[4], emission[4];
    GLfloat shininess;
};

static void set4(GLfloat* d, float r, float g, float b, float a)
{
    d[0] = r; d[1] = g; d[2] = b; d[3] = a;
}

void CALLBACK display()
{
    static const GLfloat zero[4] = { 0, 0, 0, 1 };
    static const GLfloat diffuse[4] = { 0.1f, 0.5f, 0.8f, 1 };
    const float x[4] = { -3.75f, -1.25f, 1.25f, 3.75f };
    const float y[3] = { 3, 0, -3 };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int row = 2; row >= 0; row--) {
        for (int col = 0; col < 4; col++) {
            Mat m;
            if (row == 0) set4(m.ambient, 0, 0, 0, 1);
            else if (row == 1) set4(m.ambient, 0.7f, 0.7f, 0.7f, 1);
            else set4(m.ambient, 0.8f, 0.8f, 0.2f, 1);
            if (col == 1 || col == 2) set4(m.specular, 1, 1, 1, 1);
            else set4(m.specular, 0, 0, 0, 1);
            m.shininess = col == 1 ? 5.0f : col == 2 ? 100.0f : 0.0f;
            if (col == 3) set4(m.emission, 0.3f, 0.2f, 0.2f, 0);
            else set4(m.emission, 0, 0, 0, 1);

            glPushMatrix();
            glTranslatef(x[col], y[row], 0);
            glMaterialfv(GL_FRONT, GL_AMBIENT, off[AMBIENT] ? zero : m.ambient);
            glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
            glMaterialfv(GL_FRONT, GL_SPECULAR, off[SPECULAR] ? zero : m.specular);
            glMaterialf(GL_FRONT, GL_SHININESS, m.shininess);
            glMaterialfv(GL_FRONT, GL_EMISSION, off[EMISSION] ? zero : m.emission);
            auxSolidSphere(1.0);
            glPopMatrix();
        }
    }
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h * 2)
        glOrtho(-6.0, 6.0, -3.0 * (h * 2.0) / w, 3.0 * (h * 2.0) / w, -10.0, 10.0);
    else
        glOrtho(-6.0 * w / (h * 2.0), 6.0 * w / (h * 2.0), -3.0, 3.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    GLfloat ambient[] = { 0, 0, 0, 1 }, diffuse[] = { 1, 1, 1, 1 };
    GLfloat position[] = { 0, 3, 2, 0 }, lmodel[] = { 0.4f, 0.4f, 0.4f, 1 };

    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 600, 450);
    auxInitWindow("Grila de materiale");
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glClearColor(0.0f, 0.1f, 0.1f, 0.0f);
    auxKeyFunc(AUX_a, keyA);
    auxKeyFunc(AUX_s, keyS);
    auxKeyFunc(AUX_e, keyE);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
