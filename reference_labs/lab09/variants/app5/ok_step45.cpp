// Correct variant of lab 9 app 5 as a C++ file: void main, <GL\glaux.h>, a step of 45 degrees,
// glRotatef, the positional/directional switch as a bool, the light and its cube drawn by a
// function. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static float spin = 0;
static bool directional = false;

void CALLBACK onLeft(AUX_EVENTREC*) { spin += 45; if (spin >= 360) spin -= 360; }
void CALLBACK onRight(AUX_EVENTREC*) { directional = !directional; }

static void light()
{
    GLfloat pos[] = { 0, 0, 1.5f, directional ? 0.0f : 1.0f };
    glPushMatrix();
    glRotatef(spin, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glTranslatef(0, 0, 1.5f);
    glDisable(GL_LIGHTING);
    glColor3f(0, 1, 1);
    auxWireCube(0.1);
    glEnable(GL_LIGHTING);
    glPopMatrix();
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(0, 0, -5);
    light();
    auxSolidTorus(0.275, 0.85);
    glPopMatrix();
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, (double)w / h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("movelight");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glDepthFunc(GL_LESS);
    glEnable(GL_DEPTH_TEST);
    auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEDOWN, onLeft);
    auxMouseFunc(AUX_RIGHTBUTTON, AUX_MOUSEDOWN, onRight);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
