/* Buggy variant of lab 9 app 3: the keys only switch a component off (flag = 1), a second press
 * does not bring it back. Must lose toggles_back. */
/*
 * Laborator 9, Aplicatia 3, pe material.c: ca sa se vada ce setare de
 * material da aspectul fiecarei coloane si fiecarei linii, tastele anuleaza
 * cate o componenta in toate sferele (a doua apasare o readuce):
 * tasta a: reflexia ambientala (liniile 2 si 3 ajung ca linia 1);
 * tasta s: reflexia speculara (coloanele 2 si 3 ajung ca prima coloana);
 * tasta e: emisia (coloana 4 ajunge ca prima coloana).
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int faraAmbient = 0, faraSpeculara = 0, faraEmisie = 0;

void CALLBACK ComutaAmbient(void) { faraAmbient = 1; }
void CALLBACK ComutaSpeculara(void) { faraSpeculara = 1; }
void CALLBACK ComutaEmisie(void) { faraEmisie = 1; }


/* o sfera a grilei, in coloana si linia date, cu materialul ei */
static void sfera(GLfloat x, GLfloat y, GLfloat *ambient, GLfloat *difuza,
                  GLfloat *speculara, GLfloat *stralucire, GLfloat *emisie)
{
    GLfloat no_mat[] = { 0.0, 0.0, 0.0, 1.0 };

    glPushMatrix();
    glTranslatef(x, y, 0.0);
    glMaterialfv(GL_FRONT, GL_AMBIENT, faraAmbient ? no_mat : ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, difuza);
    glMaterialfv(GL_FRONT, GL_SPECULAR, faraSpeculara ? no_mat : speculara);
    glMaterialfv(GL_FRONT, GL_SHININESS, stralucire);
    glMaterialfv(GL_FRONT, GL_EMISSION, faraEmisie ? no_mat : emisie);
    auxSolidSphere(1.0);
    glPopMatrix();
}

void myinit(void)
{
    GLfloat ambient[] = { 0.0, 0.0, 0.0, 1.0 };
    GLfloat diffuse[] = { 1.0, 1.0, 1.0, 1.0 };
    GLfloat position[] = { 0.0, 3.0, 2.0, 0.0 };
    GLfloat lmodel_ambient[] = { 0.4, 0.4, 0.4, 1.0 };
    GLfloat local_view[] = { 0.0 };

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient);
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    glClearColor(0.0, 0.1, 0.1, 0.0);
}

void CALLBACK display(void)
{
    GLfloat no_mat[] = { 0.0, 0.0, 0.0, 1.0 };
    GLfloat mat_ambient[] = { 0.7, 0.7, 0.7, 1.0 };
    GLfloat mat_ambient_color[] = { 0.8, 0.8, 0.2, 1.0 };
    GLfloat mat_diffuse[] = { 0.1, 0.5, 0.8, 1.0 };
    GLfloat mat_specular[] = { 1.0, 1.0, 1.0, 1.0 };
    GLfloat no_shininess[] = { 0.0 };
    GLfloat low_shininess[] = { 5.0 };
    GLfloat high_shininess[] = { 100.0 };
    GLfloat mat_emission[] = { 0.3, 0.2, 0.2, 0.0 };
    GLfloat *ambient[3];
    GLfloat y[3] = { 3.0, 0.0, -3.0 };
    int linie;

    /* linia 1: fara reflexie ambientala; 2: ambientala alba; 3: ambientala colorata */
    ambient[0] = no_mat;
    ambient[1] = mat_ambient;
    ambient[2] = mat_ambient_color;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (linie = 0; linie < 3; linie++) {
        /* doar reflexie difuza */
        sfera(-3.75, y[linie], ambient[linie], mat_diffuse, no_mat, no_shininess, no_mat);
        /* difuza si speculara, mat */
        sfera(-1.25, y[linie], ambient[linie], mat_diffuse, mat_specular, low_shininess, no_mat);
        /* difuza si speculara, lucios */
        sfera(1.25, y[linie], ambient[linie], mat_diffuse, mat_specular, high_shininess, no_mat);
        /* difuza si emisie */
        sfera(3.75, y[linie], ambient[linie], mat_diffuse, no_mat, no_shininess, mat_emission);
    }
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= (h * 2))
        glOrtho(-6.0, 6.0, -3.0 * ((GLfloat) h * 2) / (GLfloat) w,
                3.0 * ((GLfloat) h * 2) / (GLfloat) w, -10.0, 10.0);
    else
        glOrtho(-6.0 * (GLfloat) w / ((GLfloat) h * 2),
                6.0 * (GLfloat) w / ((GLfloat) h * 2), -3.0, 3.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 600, 450);
    auxInitWindow("Materiale");
    myinit();
    auxKeyFunc(AUX_a, ComutaAmbient);
    auxKeyFunc(AUX_s, ComutaSpeculara);
    auxKeyFunc(AUX_e, ComutaEmisie);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
