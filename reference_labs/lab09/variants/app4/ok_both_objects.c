/* Correct variant of lab 9 app 4, written differently from the reference: keys R, G, B (and r, g,
 * b) change the cone and, in the opposite direction, the sphere; glColor3f with
 * GL_AMBIENT_AND_DIFFUSE; a step of 0.2 that wraps with fmod; the colours start red and blue as
 * in application 2. Must get full marks. */
#include "glos.h"

#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

float con[3] = { 0.9f, 0.1f, 0.1f };
float sfera[3] = { 0.1f, 0.3f, 0.9f };

static void pas(int k)
{
    con[k] = (float) fmod(con[k] + 0.2, 1.0);
    sfera[k] = 1.0f - con[k];
}

void CALLBACK rosu(void) { pas(0); }
void CALLBACK verde(void) { pas(1); }
void CALLBACK albastru(void) { pas(2); }

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(con[0], con[1], con[2]);
    glPushMatrix();
    glTranslatef(-0.75f, -0.5f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    auxSolidCone(1.0, 2.0);
    glPopMatrix();
    glColor3f(sfera[0], sfera[1], sfera[2]);
    glPushMatrix();
    glTranslatef(0.75f, 0.0f, -1.0f);
    auxSolidSphere(1.0);
    glPopMatrix();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-2.5, 2.5, -2.5 * h / w, 2.5 * h / w, -10.0, 10.0);
    else
        glOrtho(-2.5 * w / h, 2.5 * w / h, -2.5, 2.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    GLfloat specular[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    GLfloat pozitie[] = { 1.0f, 1.0f, 1.0f, 0.0f };

    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Con si sfera cu glColor");
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, pozitie);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    auxKeyFunc(AUX_R, rosu);
    auxKeyFunc(AUX_r, rosu);
    auxKeyFunc(AUX_G, verde);
    auxKeyFunc(AUX_g, verde);
    auxKeyFunc(AUX_B, albastru);
    auxKeyFunc(AUX_b, albastru);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
