// Correct variant of lab 12 as a C++ file: void main, <GL\glaux.h>, the swing moves by itself only
// (auxIdleFunc, double buffer, no keys), its angle a triangle wave between -25 and 25 degrees; the
// view from above is a rotation at the start of display, right after glLoadIdentity; the posts
// and the bar are gluCylinder, the seat auxSolidBox, the base auxSolidCube scaled flat.
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static GLUquadricObj* quad;
static float angle = 0, step = 2.5f;

static void colour(float r, float g, float b) { glColor3f(r, g, b); }

static void post(float x)
{
    glPushMatrix();
    glTranslatef(x, -1.5f, 0);
    glRotatef(-90, 1, 0, 0);
    gluCylinder(quad, 0.07, 0.07, 3.0, 12, 1);
    glPopMatrix();
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0, 0, -9);
    glRotatef(35, 1, 0, 0);           // seen from above
    glRotatef(20, 0, 1, 0);

    colour(0.3f, 0.3f, 0.9f);         // base
    glPushMatrix();
    glTranslatef(0, -1.6f, 0);
    glScalef(4, 0.1f, 1.5f);
    auxSolidCube(1.0);
    glPopMatrix();

    colour(0.9f, 0.5f, 0.1f);         // posts
    post(-1.7f);
    post(1.7f);

    colour(0.6f, 0.6f, 0.6f);         // top bar
    glPushMatrix();
    glTranslatef(-1.8f, 1.5f, 0);
    glRotatef(90, 0, 1, 0);
    gluCylinder(quad, 0.08, 0.08, 3.6, 12, 1);
    glPopMatrix();

    glPushMatrix();                   // the swinging part
    glTranslatef(0, 1.5f, 0);
    glRotatef(angle, 1, 0, 0);
    colour(0.2f, 0.8f, 0.2f);         // ropes
    for (int s = -1; s <= 1; s += 2) {
        glPushMatrix();
        glTranslatef(s * 0.6f, 0, 0);
        glRotatef(90, 1, 0, 0);
        gluCylinder(quad, 0.02, 0.02, 2.3, 8, 1);
        glPopMatrix();
    }
    colour(0.9f, 0.1f, 0.3f);         // seat
    glTranslatef(0, -2.3f, 0);
    auxSolidBox(1.3, 0.1, 0.5);
    glPopMatrix();

    auxSwapBuffers();
}

void CALLBACK idle()
{
    angle += step;
    if (angle > 25 || angle < -25) step = -step;
    display();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)w / h, 1, 30);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    const GLfloat light[] = { -1, 3, 2, 0 };
    auxInitDisplayMode(AUX_DOUBLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 400);
    auxInitWindow("Leagan");
    quad = gluNewQuadric();
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glClearColor(1, 1, 1, 1);
    auxReshapeFunc(reshape);
    auxIdleFunc(idle);
    auxMainLoop(display);
}
