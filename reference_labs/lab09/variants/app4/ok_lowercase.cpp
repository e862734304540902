// Correct variant of lab 9 app 4 as a C++ file: void main, <GL\glaux.h>, lowercase keys only
// (AUX_r, AUX_g, AUX_b, as a key pressed without Shift), the colours in a struct with a step of
// 0.25 and a wrap to 0, the sphere's colour on keys 1, 2, 3. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

struct Colour {
    GLfloat c[4];
    void bump(int i) { c[i] += 0.25f; if (c[i] > 1.01f) c[i] = 0.0f; }
};
static Colour cone = { { 0.75f, 0.25f, 0.0f, 1.0f } };
static Colour sphere = { { 0.0f, 0.5f, 0.75f, 1.0f } };

void CALLBACK coneR() { cone.bump(0); }
void CALLBACK coneG() { cone.bump(1); }
void CALLBACK coneB() { cone.bump(2); }
void CALLBACK sphR() { sphere.bump(0); }
void CALLBACK sphG() { sphere.bump(1); }
void CALLBACK sphB() { sphere.bump(2); }

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor4fv(cone.c);
    glPushMatrix();
    glTranslatef(-0.75f, -0.5f, 0);
    glRotatef(270, 1, 0, 0);
    auxSolidCone(1, 2);
    glPopMatrix();
    glColor4fv(sphere.c);
    glPushMatrix();
    glTranslatef(0.75f, 0, -1);
    auxSolidSphere(1);
    glPopMatrix();
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double r = w <= h ? (double)h / w : (double)w / h;
    if (w <= h) glOrtho(-2.5, 2.5, -2.5 * r, 2.5 * r, -10, 10);
    else glOrtho(-2.5 * r, 2.5 * r, -2.5, 2.5, -10, 10);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    const GLfloat ambient[] = { 0.2f, 0.2f, 0.2f, 1 }, specular[] = { 1, 1, 1, 1 };
    const GLfloat position[] = { 1, 1, 1, 0 };
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("cone.c with glColor");
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 50);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    auxKeyFunc(AUX_r, coneR);
    auxKeyFunc(AUX_g, coneG);
    auxKeyFunc(AUX_b, coneB);
    auxKeyFunc(AUX_1, sphR);
    auxKeyFunc(AUX_2, sphG);
    auxKeyFunc(AUX_3, sphB);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
