/* Buggy variant of lab 12: the swing never moves: the idle function redraws but does not change
 * the angle and no key pushes it. Must lose swings and keeps_swinging. */
/*
 * Laborator 12: un leagan din cilindri (GLU) si paralelipipede (GLAUX).
 * Fiecare element are alta culoare (GL_COLOR_MATERIAL), scena este iluminata
 * si rotita global ca sa fie vazuta de sus (rotatia face parte din transformarea
 * de vizualizare, in myReshape). Leaganul se balanseaza singur
 * (auxIdleFunc, dublu buffer); SPACE opreste/porneste miscarea, sagetile
 * stanga/dreapta il imping cand este oprit.
 */
#include "glos.h"

#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLUquadricObj *q;
static GLfloat faza = 0.0;          /* unghiul = 30 * sin(faza) */
static int automat = 1;

void CALLBACK PornesteOpreste(void) { automat = !automat; }
void CALLBACK ImpingeInainte(void) { faza += 0.3; }
void CALLBACK ImpingeInapoi(void) { faza -= 0.3; }

/* un cilindru intre doua puncte din planul x = const */
static void stalp(GLfloat x, GLfloat y0, GLfloat z0, GLfloat y1, GLfloat z1, GLfloat raza)
{
    GLfloat dy = y1 - y0, dz = z1 - z0;
    GLfloat lungime = sqrt(dy * dy + dz * dz);
    GLfloat unghi = atan2(dy, dz) * 180.0 / 3.14159265;

    glPushMatrix();
    glTranslatef(x, y0, z0);
    glRotatef(-unghi, 1.0, 0.0, 0.0);     /* axa z a cilindrului spre capatul 2 */
    gluCylinder(q, raza, raza, lungime, 16, 2);
    glPopMatrix();
}

void myinit(void)
{
    GLfloat position[] = { 1.0, 2.0, 3.0, 0.0 };
    GLfloat ambient[] = { 0.3, 0.3, 0.3, 1.0 };

    q = gluNewQuadric();
    gluQuadricNormals(q, GLU_SMOOTH);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glClearColor(0.75, 0.85, 1.0, 1.0);
}

void CALLBACK display(void)
{
    GLfloat unghi = 30.0 * sin(faza);
    int i;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();

    /* talpa: doua paralelipipede pe sol */
    glColor3f(0.2, 0.6, 0.2);
    for (i = -1; i <= 1; i += 2) {
        glPushMatrix();
        glTranslatef(i * 1.6, -1.55, 0.0);
        auxSolidBox(0.2, 0.1, 2.0);
        glPopMatrix();
    }

    /* picioarele in forma de A: cilindri maro */
    glColor3f(0.55, 0.3, 0.1);
    for (i = -1; i <= 1; i += 2) {
        stalp(i * 1.6, -1.5, -0.9, 1.5, 0.0, 0.06);
        stalp(i * 1.6, -1.5, 0.9, 1.5, 0.0, 0.06);
    }

    /* bara de sus: cilindru gri, de-a lungul axei x */
    glColor3f(0.6, 0.6, 0.65);
    glPushMatrix();
    glTranslatef(-1.7, 1.5, 0.0);
    glRotatef(90.0, 0.0, 1.0, 0.0);
    gluCylinder(q, 0.07, 0.07, 3.4, 16, 2);
    glPopMatrix();

    /* partea care se balanseaza: se roteste in jurul barei de sus */
    glPushMatrix();
    glTranslatef(0.0, 1.5, 0.0);
    glRotatef(unghi, 1.0, 0.0, 0.0);
    glTranslatef(0.0, -1.5, 0.0);

    /* lanturile: cilindri subtiri galbeni */
    glColor3f(0.9, 0.8, 0.1);
    for (i = -1; i <= 1; i += 2)
        stalp(i * 0.6, 1.5, 0.0, -0.9, 0.0, 0.02);

    /* scaunul: paralelipiped rosu */
    glColor3f(0.8, 0.1, 0.1);
    glPushMatrix();
    glTranslatef(0.0, -0.95, 0.0);
    auxSolidBox(1.4, 0.08, 0.5);
    glPopMatrix();

    /* spatarul: paralelipiped albastru */
    glColor3f(0.1, 0.2, 0.8);
    glPushMatrix();
    glTranslatef(0.0, -0.7, -0.23);
    auxSolidBox(1.4, 0.45, 0.05);
    glPopMatrix();
    glPopMatrix();

    glPopMatrix();
    auxSwapBuffers();
}

void CALLBACK IdleFunction(void)
{
    display();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLfloat) w / (GLfloat) h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -8.0);
    /* transformarea de vizualizare: scena rotita global, vazuta de sus */
    glRotatef(55.0, 1.0, 0.0, 0.0);
    glRotatef(-30.0, 0.0, 1.0, 0.0);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_DOUBLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 400);
    auxInitWindow("Leagan");
    myinit();
    auxKeyFunc(AUX_SPACE, PornesteOpreste);

    auxReshapeFunc(myReshape);
    auxIdleFunc(IdleFunction);
    auxMainLoop(display);
    return(0);
}
