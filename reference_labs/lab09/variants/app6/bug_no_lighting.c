/* Buggy variant of lab 9 app 6: the normals are right but lighting is never enabled (glEnable of
 * GL_LIGHTING and GL_LIGHT0 left out): the cube is one flat colour and moving the source changes
 * nothing. Must lose shaded and light_moves. */
/*
 * Laborator 9, Aplicatia 6: cubul iluminat, cu normalele in varfuri calculate
 * ca medie aritmetica a normalelor celor trei fete care se intalnesc in varf:
 * N = (N1 + N2 + N3) / 3. Sagetile muta sursa de lumina.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLfloat sursa[4] = { 1.0, 1.0, 2.0, 1.0 };

void CALLBACK SursaStanga(void) { sursa[0] -= 0.5; }
void CALLBACK SursaDreapta(void) { sursa[0] += 0.5; }
void CALLBACK SursaSus(void) { sursa[1] += 0.5; }
void CALLBACK SursaJos(void) { sursa[1] -= 0.5; }

/* varful (x, y, z) al cubului de latura 1 cu normala medie a celor 3 fete */
static void varf(GLfloat x, GLfloat y, GLfloat z)
{
    GLfloat nx = (x > 0 ? 1.0 : -1.0), ny = (y > 0 ? 1.0 : -1.0), nz = (z > 0 ? 1.0 : -1.0);
    glNormal3f(nx / 3.0, ny / 3.0, nz / 3.0);
    glVertex3f(x, y, z);
}

void deseneazaCub(void)
{
    glBegin(GL_QUADS);
        varf(-0.5, -0.5, 0.5); varf(0.5, -0.5, 0.5); varf(0.5, 0.5, 0.5); varf(-0.5, 0.5, 0.5);
        varf(-0.5, -0.5, -0.5); varf(-0.5, 0.5, -0.5); varf(0.5, 0.5, -0.5); varf(0.5, -0.5, -0.5);
        varf(0.5, -0.5, 0.5); varf(0.5, -0.5, -0.5); varf(0.5, 0.5, -0.5); varf(0.5, 0.5, 0.5);
        varf(-0.5, -0.5, -0.5); varf(-0.5, -0.5, 0.5); varf(-0.5, 0.5, 0.5); varf(-0.5, 0.5, -0.5);
        varf(-0.5, 0.5, 0.5); varf(0.5, 0.5, 0.5); varf(0.5, 0.5, -0.5); varf(-0.5, 0.5, -0.5);
        varf(-0.5, -0.5, -0.5); varf(0.5, -0.5, -0.5); varf(0.5, -0.5, 0.5); varf(-0.5, -0.5, 0.5);
    glEnd();
}

void myinit(void)
{
    GLfloat mat_diffuse[] = { 0.8, 0.5, 0.2, 1.0 };
    GLfloat mat_specular[] = { 0.5, 0.5, 0.5, 1.0 };

    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glColor3f(0.8, 0.5, 0.2);

    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, sursa);
    glRotatef(30.0, 1.0, 0.0, 0.0);
    glRotatef(-40.0, 0.0, 1.0, 0.0);
    deseneazaCub();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-1.0, 1.0, -1.0 * (GLfloat)h / (GLfloat)w,
                1.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-1.0 * (GLfloat)w / (GLfloat)h,
                1.0 * (GLfloat)w / (GLfloat)h, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void main(void)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Cub iluminat");
    myinit();
    auxKeyFunc(AUX_LEFT, SursaStanga);
    auxKeyFunc(AUX_RIGHT, SursaDreapta);
    auxKeyFunc(AUX_UP, SursaSus);
    auxKeyFunc(AUX_DOWN, SursaJos);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
