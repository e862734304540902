/* Buggy variant of lab 9 app 1: key s zeroes the source's own GL_AMBIENT component, which
 * teaamb.c already sets to zero, instead of the global ambient light (GL_LIGHT_MODEL_AMBIENT):
 * nothing changes. Must lose source_only. */
/*
 * Laborator 9, Aplicatia 1, pe teaamb.c:
 * tasta a: doar lumina ambientala (sursa 0 dezactivata);
 * tasta s: doar sursa (lumina ambientala globala 0);
 * tasta n: ambele, ca la inceput;
 * sagetile: muta sursa de lumina (directia ei);
 * tasta d: schimba culoarea ceainicelor (coeficientul de reflexie difuza).
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int mod = 0;          /* 0 ambele, 1 doar ambientala, 2 doar sursa */
static int culoare = 0;
static GLfloat light_position[] = { 1.0, 0.0, 0.0, 0.0 };
static GLfloat difuze[4][4] = {
    { 0.8, 0.8, 0.8, 1.0 }, { 0.9, 0.1, 0.1, 1.0 },
    { 0.1, 0.8, 0.1, 1.0 }, { 0.2, 0.3, 1.0, 1.0 } };

void CALLBACK DoarAmbientala(void) { mod = 1; }
void CALLBACK DoarSursa(void) { mod = 2; }
void CALLBACK Ambele(void) { mod = 0; }
void CALLBACK SursaStanga(void) { light_position[0] -= 0.5; }
void CALLBACK SursaDreapta(void) { light_position[0] += 0.5; }
void CALLBACK SursaSus(void) { light_position[1] += 0.5; }
void CALLBACK SursaJos(void) { light_position[1] -= 0.5; }
void CALLBACK SchimbaCuloarea(void) { culoare = (culoare + 1) % 4; }

void myinit(void)
{
    GLfloat light_ambient[] = { 0.0, 0.0, 0.0, 1.0 };
    GLfloat light_diffuse[] = { 1.0, 1.0, 1.0, 1.0 };
    GLfloat light_specular[] = { 1.0, 1.0, 1.0, 1.0 };

    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);

    glFrontFace(GL_CW);
    glEnable(GL_LIGHTING);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glDepthFunc(GL_LESS);
    glEnable(GL_DEPTH_TEST);
}

void CALLBACK display(void)
{
    GLfloat global_ambient[] = { 0.75, 0.75, 0.75, 1.0 };
    GLfloat no_ambient[] = { 0.0, 0.0, 0.0, 1.0 };
    GLfloat low_ambient[] = { 0.1, 0.1, 0.1, 1.0 };
    GLfloat more_ambient[] = { 0.4, 0.4, 0.4, 1.0 };
    GLfloat most_ambient[] = { 1.0, 1.0, 1.0, 1.0 };

    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
    glLightfv(GL_LIGHT0, GL_AMBIENT, no_ambient);

    if (mod == 1)
        glDisable(GL_LIGHT0);
    else
        glEnable(GL_LIGHT0);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, difuze[culoare]);

    glMaterialfv(GL_FRONT, GL_AMBIENT, low_ambient);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0);
    glPushMatrix();
    glTranslatef(0.0, 2.0, 0.0);
    auxSolidTeapot(1.0);
    glPopMatrix();

    glMaterialfv(GL_FRONT, GL_AMBIENT, more_ambient);
    glPushMatrix();
    glTranslatef(0.0, 0.0, 0.0);
    auxSolidTeapot(1.0);
    glPopMatrix();

    glMaterialfv(GL_FRONT, GL_AMBIENT, most_ambient);
    glPushMatrix();
    glTranslatef(0.0, -2.0, 0.0);
    auxSolidTeapot(1.0);
    glPopMatrix();

    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-4.0, 4.0, -4.0 * (GLfloat) h / (GLfloat) w,
                4.0 * (GLfloat) h / (GLfloat) w, -10.0, 10.0);
    else
        glOrtho(-4.0 * (GLfloat) w / (GLfloat) h,
                4.0 * (GLfloat) w / (GLfloat) h, -4.0, 4.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Ceainice");
    myinit();
    auxKeyFunc(AUX_a, DoarAmbientala);
    auxKeyFunc(AUX_s, DoarSursa);
    auxKeyFunc(AUX_n, Ambele);
    auxKeyFunc(AUX_LEFT, SursaStanga);
    auxKeyFunc(AUX_RIGHT, SursaDreapta);
    auxKeyFunc(AUX_UP, SursaSus);
    auxKeyFunc(AUX_DOWN, SursaJos);
    auxKeyFunc(AUX_d, SchimbaCuloarea);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
