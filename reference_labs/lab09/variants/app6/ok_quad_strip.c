/* Correct variant of lab 9 app 6, written differently from the reference: the four side faces as
 * one GL_QUAD_STRIP and the top and bottom as GL_QUADS, each vertex normal written out as
 * (N1 + N2 + N3) / 3 exactly as the manual's formula (not normalised, GL_NORMALIZE on), the source
 * moved by 1.0 a press, a green material, another window position. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLfloat lumina[] = { 0.0, 2.0, 3.0, 1.0 };

void CALLBACK st(void) { lumina[0] -= 1.0; }
void CALLBACK dr(void) { lumina[0] += 1.0; }
void CALLBACK su(void) { lumina[1] += 1.0; }
void CALLBACK jo(void) { lumina[1] -= 1.0; }

/* normala medie in varful (x, y, z): (N1 + N2 + N3) / 3 */
void nv(float x, float y, float z)
{
    float n1[3], n2[3], n3[3];
    n1[0] = x > 0 ? 1 : -1; n1[1] = 0; n1[2] = 0;
    n2[0] = 0; n2[1] = y > 0 ? 1 : -1; n2[2] = 0;
    n3[0] = 0; n3[1] = 0; n3[2] = z > 0 ? 1 : -1;
    glNormal3f((n1[0] + n2[0] + n3[0]) / 3, (n1[1] + n2[1] + n3[1]) / 3,
               (n1[2] + n2[2] + n3[2]) / 3);
    glVertex3f(x, y, z);
}

void cub(void)
{
    float h = 0.5;

    glBegin(GL_QUAD_STRIP);
    nv(-h, -h, h); nv(-h, h, h);
    nv(h, -h, h); nv(h, h, h);
    nv(h, -h, -h); nv(h, h, -h);
    nv(-h, -h, -h); nv(-h, h, -h);
    nv(-h, -h, h); nv(-h, h, h);
    glEnd();
    glBegin(GL_QUADS);
    nv(-h, h, h); nv(h, h, h); nv(h, h, -h); nv(-h, h, -h);
    nv(-h, -h, h); nv(-h, -h, -h); nv(h, -h, -h); nv(h, -h, h);
    glEnd();
}

void CALLBACK afiseaza(void)
{
    GLfloat verde[] = { 0.3, 0.8, 0.3, 1.0 };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, lumina);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, verde);
    glRotatef(30.0, 1.0, 0.0, 0.0);
    glRotatef(-40.0, 0.0, 1.0, 0.0);
    cub();
    glFlush();
}

void CALLBACK redim(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0);
    else
        glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(300, 200, 300, 300);
    auxInitWindow("Cubul iluminat");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    auxKeyFunc(AUX_LEFT, st);
    auxKeyFunc(AUX_RIGHT, dr);
    auxKeyFunc(AUX_UP, su);
    auxKeyFunc(AUX_DOWN, jo);
    auxReshapeFunc(redim);
    auxMainLoop(afiseaza);
    return 0;
}
