/* Buggy variant of lab 4 app 2: the disc sector and the circle sector are drawn as whole
 * discs with gluDisk, not as sectors with gluPartialDisk. Must lose discs_and_sectors. */
/*
 * Laborator 4, Aplicatia 2: toate obiectele din cvadrice GLU, fiecare plasat cu
 * glPushMatrix/glTranslatef/glPopMatrix: sfera, cilindru, con, disc, cerc,
 * sector de disc, sector de cerc, cub, prisma hexagonala, prisma triunghiulara,
 * piramida cu baza patrat, trunchi de piramida, hexagon, pentagon, triunghi.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

void myinit(void);
void CALLBACK display(void);
void CALLBACK myReshape(GLsizei w, GLsizei h);

GLUquadricObj *q;

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
    q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_LINE);
}

/* corpurile 3D sunt inclinate ca sa se vada si baza */
static void inclina(void)
{
    glRotatef(-60, 1, 0, 0);
    glRotatef(20, 0, 0, 1);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();

    /* randul de sus: corpuri rotunde si discuri */
    glColor3f(1.0, 0.0, 0.0);
    glPushMatrix();                          /* sfera */
    glTranslatef(-200, 100, 0);
    inclina();
    gluSphere(q, 35, 16, 12);
    glPopMatrix();

    glColor3f(0.0, 0.5, 0.0);
    glPushMatrix();                          /* cilindru */
    glTranslatef(-100, 75, 0);
    inclina();
    gluCylinder(q, 30, 30, 60, 20, 4);
    glPopMatrix();

    glColor3f(0.0, 0.0, 1.0);
    glPushMatrix();                          /* con */
    glTranslatef(0, 75, 0);
    inclina();
    gluCylinder(q, 30, 0, 60, 20, 4);
    glPopMatrix();

    glColor3f(0.6, 0.0, 0.6);
    glPushMatrix();                          /* disc */
    glTranslatef(100, 100, 0);
    gluDisk(q, 12, 35, 20, 3);
    glPopMatrix();

    glColor3f(0.0, 0.5, 0.5);
    glPushMatrix();                          /* cerc */
    glTranslatef(200, 100, 0);
    gluDisk(q, 34, 35, 60, 1);
    glPopMatrix();

    /* randul din mijloc: sectoare si corpuri cu muchii */
    glColor3f(0.8, 0.4, 0.0);
    glPushMatrix();                          /* sector de disc */
    glTranslatef(-200, 0, 0);
    gluDisk(q, 12, 35, 20, 3);
    glPopMatrix();

    glColor3f(0.4, 0.4, 0.4);
    glPushMatrix();                          /* sector de cerc */
    glTranslatef(-100, 0, 0);
    gluDisk(q, 0, 35, 20, 1);
    glPopMatrix();

    glColor3f(1.0, 0.0, 0.0);
    glPushMatrix();                          /* cub: 4 laturi, inaltimea = latura */
    glTranslatef(0, -25, 0);
    inclina();
    glRotatef(45, 0, 0, 1);
    gluCylinder(q, 35, 35, 49.5, 4, 1);
    glPopMatrix();

    glColor3f(0.0, 0.5, 0.0);
    glPushMatrix();                          /* prisma hexagonala */
    glTranslatef(100, -25, 0);
    inclina();
    gluCylinder(q, 35, 35, 50, 6, 1);
    glPopMatrix();

    glColor3f(0.0, 0.0, 1.0);
    glPushMatrix();                          /* prisma triunghiulara */
    glTranslatef(200, -25, 0);
    inclina();
    gluCylinder(q, 35, 35, 50, 3, 1);
    glPopMatrix();

    /* randul de jos: piramide si poligoane regulate */
    glColor3f(0.6, 0.0, 0.6);
    glPushMatrix();                          /* piramida cu baza patrat */
    glTranslatef(-200, -125, 0);
    inclina();
    gluCylinder(q, 35, 0, 50, 4, 1);
    glPopMatrix();

    glColor3f(0.0, 0.5, 0.5);
    glPushMatrix();                          /* trunchi de piramida */
    glTranslatef(-100, -125, 0);
    inclina();
    gluCylinder(q, 35, 15, 40, 4, 1);
    glPopMatrix();

    glColor3f(0.8, 0.4, 0.0);
    glPushMatrix();                          /* hexagon */
    glTranslatef(0, -110, 0);
    gluDisk(q, 0, 35, 6, 1);
    glPopMatrix();

    glColor3f(0.4, 0.4, 0.4);
    glPushMatrix();                          /* pentagon */
    glTranslatef(100, -110, 0);
    gluDisk(q, 0, 35, 5, 1);
    glPopMatrix();

    glColor3f(1.0, 0.0, 0.0);
    glPushMatrix();                          /* triunghi */
    glTranslatef(200, -110, 0);
    gluDisk(q, 0, 35, 3, 1);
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
        glOrtho(-160.0, 160.0, -160.0 * (GLfloat)h / (GLfloat)w,
                160.0 * (GLfloat)h / (GLfloat)w, -160.0, 160.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -160.0, 160.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 500, 320);
    auxInitWindow("Cvadrice");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
