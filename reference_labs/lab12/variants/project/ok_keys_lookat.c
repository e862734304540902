/* Correct variant of lab 12, written differently from the reference: the swing moves only on the
 * arrow keys (10 degrees a press, within +-40), single buffer, no idle function; each part gets
 * its own material with glMaterialfv (no GL_COLOR_MATERIAL); the legs and chains are
 * auxSolidCylinder, the seat and the base auxSolidBox; the view from above is gluLookAt in the
 * reshape. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static float unghi = 0.0f;

void CALLBACK Inainte(void) { if (unghi < 40.0f) unghi += 10.0f; }
void CALLBACK Inapoi(void) { if (unghi > -40.0f) unghi -= 10.0f; }

static void material(float r, float g, float b)
{
    GLfloat c[4];
    c[0] = r; c[1] = g; c[2] = b; c[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
}

/* cilindru vertical intre y = 0 si y = inaltime; auxSolidCylinder atarna de la y = 1 in jos */
static void stalp(float x, float z, float inaltime, float raza)
{
    glPushMatrix();
    glTranslatef(x, inaltime - 1.0f, z);
    auxSolidCylinder(raza, inaltime);
    glPopMatrix();
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    material(0.1f, 0.6f, 0.1f);                 /* placa de baza */
    glPushMatrix();
    glTranslatef(0.0f, -0.05f, 0.0f);
    auxSolidBox(4.0, 0.1, 2.0);
    glPopMatrix();

    material(0.6f, 0.35f, 0.1f);                /* stalpii */
    stalp(-1.6f, 0.0f, 3.0f, 0.08f);
    stalp(1.6f, 0.0f, 3.0f, 0.08f);

    material(0.7f, 0.7f, 0.75f);                /* bara de sus */
    glPushMatrix();
    glTranslatef(0.0f, 3.0f, 0.0f);
    auxSolidBox(3.4, 0.12, 0.12);
    glPopMatrix();

    glPushMatrix();                             /* partea care se balanseaza */
    glTranslatef(0.0f, 3.0f, 0.0f);
    glRotatef(unghi, 1.0f, 0.0f, 0.0f);
    material(0.9f, 0.85f, 0.1f);                /* lanturile, atarnate de bara */
    glPushMatrix();
    glTranslatef(-0.6f, -1.0f, 0.0f);
    auxSolidCylinder(0.02, 2.2);
    glTranslatef(1.2f, 0.0f, 0.0f);
    auxSolidCylinder(0.02, 2.2);
    glPopMatrix();
    material(0.8f, 0.1f, 0.1f);                 /* scaunul */
    glTranslatef(0.0f, -2.2f, 0.0f);
    auxSolidBox(1.4, 0.1, 0.6);
    glPopMatrix();

    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (GLfloat) w / (GLfloat) h, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(4.0, 7.0, 7.0, 0.0, 1.2, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char** argv)
{
    GLfloat lumina[] = { 2.0, 6.0, 4.0, 0.0 };

    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 400);
    auxInitWindow("Leagan cu taste");
    glLightfv(GL_LIGHT0, GL_POSITION, lumina);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.9, 0.9, 0.8, 1.0);
    auxKeyFunc(AUX_RIGHT, Inainte);
    auxKeyFunc(AUX_LEFT, Inapoi);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
