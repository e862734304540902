/* Buggy variant of lab 9 app 6: each vertex gets the normal of the face being drawn (24 normals,
 * but not averaged) and the source is directional: every face is lit evenly, the cube shows three
 * flat faces. Must lose shaded. */
/*
 * Laborator 9, Aplicatia 6: cubul iluminat, cu normalele in varfuri calculate
 * ca medie aritmetica a normalelor celor trei fete care se intalnesc in varf:
 * N = (N1 + N2 + N3) / 3. Sagetile muta sursa de lumina.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLfloat sursa[4] = { 1.0, 1.0, 2.0, 0.0 };
static GLfloat fata[3];

void CALLBACK SursaStanga(void) { sursa[0] -= 0.5; }
void CALLBACK SursaDreapta(void) { sursa[0] += 0.5; }
void CALLBACK SursaSus(void) { sursa[1] += 0.5; }
void CALLBACK SursaJos(void) { sursa[1] -= 0.5; }

/* varful (x, y, z) cu normala fetei curente */
static void varf(GLfloat x, GLfloat y, GLfloat z)
{
    glNormal3fv(fata);
    glVertex3f(x, y, z);
}

static void normala(GLfloat x, GLfloat y, GLfloat z)
{
    fata[0] = x; fata[1] = y; fata[2] = z;
}

void deseneazaCub(void)
{
    glBegin(GL_QUADS);
        normala(0.0, 0.0, 1.0);
        varf(-0.5, -0.5, 0.5); varf(0.5, -0.5, 0.5); varf(0.5, 0.5, 0.5); varf(-0.5, 0.5, 0.5);
        normala(0.0, 0.0, -1.0);
        varf(-0.5, -0.5, -0.5); varf(-0.5, 0.5, -0.5); varf(0.5, 0.5, -0.5); varf(0.5, -0.5, -0.5);
        normala(1.0, 0.0, 0.0);
        varf(0.5, -0.5, 0.5); varf(0.5, -0.5, -0.5); varf(0.5, 0.5, -0.5); varf(0.5, 0.5, 0.5);
        normala(-1.0, 0.0, 0.0);
        varf(-0.5, -0.5, -0.5); varf(-0.5, -0.5, 0.5); varf(-0.5, 0.5, 0.5); varf(-0.5, 0.5, -0.5);
        normala(0.0, 1.0, 0.0);
        varf(-0.5, 0.5, 0.5); varf(0.5, 0.5, 0.5); varf(0.5, 0.5, -0.5); varf(-0.5, 0.5, -0.5);
        normala(0.0, -1.0, 0.0);
        varf(-0.5, -0.5, -0.5); varf(0.5, -0.5, -0.5); varf(0.5, -0.5, 0.5);
 varf(-0.5, -0.5, 0.5);
    glEnd();
}

void myinit(void)
{
    GLfloat mat_diffuse[] = { 0.8, 0.5, 0.2, 1.0 };
    GLfloat mat_specular[] = { 0.5, 0.5, 0.5, 1.0 };

    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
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
