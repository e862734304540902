// Correct variant of lab 11 app 2 as a C++ file: void main, <GL\glaux.h>, the view from behind made
// with gluLookAt (the eye moved behind the scene) instead of rotating the objects, a green sphere
// and a yellow cube at alpha 0.5. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static bool behind = false;

void CALLBACK click(AUX_EVENTREC*) { behind = !behind; }

void CALLBACK display()
{
    const GLfloat green[] = { 0.1f, 0.8f, 0.2f, 1.0f };
    const GLfloat yellow[] = { 1.0f, 0.9f, 0.1f, 0.5f };
    const GLfloat light[] = { 0.5f, 1.0f, 1.0f, 0.0f };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0, 0, behind ? -7.0 : 7.0, 0, 0, 0, 0, 1, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    glPushMatrix();
    glTranslatef(0, 0, -1);
    auxSolidSphere(0.8);
    glPopMatrix();

    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, yellow);
    glPushMatrix();
    glTranslatef(0, 0, 1);
    glRotatef(20, 0, 1, 0);
    auxSolidCube(1.3);
    glPopMatrix();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, (double)w / h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 400, 400);
    auxInitWindow("Transparenta");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEDOWN, click);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
