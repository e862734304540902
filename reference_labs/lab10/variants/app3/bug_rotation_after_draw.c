/* Buggy variant of lab 10 app 3: the rotations are called after the object is drawn, so they act
 * on nothing: the arrows do not turn the teapot. Must lose rotates. */
/*
 * Laborator 10, Aplicatia 3, pe texgen.c:
 * a) tasta p: schimba planul fata de care se genereaza coordonata s
 *    (orientarea dungilor);
 * b) tasta e: textura nu mai este solidara cu obiectul (GL_EYE_LINEAR) /
 *    din nou solidara (GL_OBJECT_LINEAR);
 * c) tasta c: schimba culorile dungilor si ale ceainicului;
 * d) sagetile: rotesc ceainicul;
 * e) tasta o: inlocuieste ceainicul cu o sfera, un cub, un tor.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

#define stripeImageWidth 32
GLubyte stripeImage[3 * stripeImageWidth];

static GLfloat planuri[3][4] = {
    { 1.0, 1.0, 1.0, 0.0 }, { 0.0, 0.0, 1.0, 0.0 }, { 1.0, 0.0, 0.0, 0.0 } };
static int plan = 0, solidara = 1, culori = 0, obiect = 0;
static GLfloat rotx = 0.0, roty = 0.0;

void makeStripeImage(void)
{
    int j;

    for (j = 0; j < stripeImageWidth; j++) {
        if (culori == 0) {
            stripeImage[3 * j] = (j <= 4) ? 255 : 0;
            stripeImage[3 * j + 1] = (j > 4) ? 255 : 0;
            stripeImage[3 * j + 2] = 0;
        } else {
            stripeImage[3 * j] = (j <= 4) ? 255 : 40;
            stripeImage[3 * j + 1] = (j <= 4) ? 255 : 60;
            stripeImage[3 * j + 2] = (j <= 4) ? 0 : 255;
        }
    }
    glTexImage1D(GL_TEXTURE_1D, 0, 3, stripeImageWidth, 0,
                 GL_RGB, GL_UNSIGNED_BYTE, stripeImage);
}

void CALLBACK SchimbaPlanul(void) { plan = (plan + 1) % 3; }
void CALLBACK SchimbaSolidar(void) { solidara = !solidara; }
void CALLBACK SchimbaCulorile(void) { culori = !culori; makeStripeImage(); }
void CALLBACK SchimbaObiectul(void) { obiect = (obiect + 1) % 4; }
void CALLBACK RotSus(void) { rotx -= 15.0; }
void CALLBACK RotJos(void) { rotx += 15.0; }
void CALLBACK RotStanga(void) { roty -= 15.0; }
void CALLBACK RotDreapta(void) { roty += 15.0; }

void myinit(void)
{
    glClearColor(0.0, 0.0, 0.0, 0.0);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    makeStripeImage();

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_1D);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0);
}

void CALLBACK display(void)
{
    GLfloat alb[] = { 0.8, 0.8, 0.8, 1.0 };
    GLfloat galbui[] = { 1.0, 0.9, 0.5, 1.0 };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, culori ? galbui : alb);

    /* planul in coordonate de observator se da cu matricea de vizualizare curenta */
    if (solidara) {
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGenfv(GL_S, GL_OBJECT_PLANE, planuri[plan]);
    } else {
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGenfv(GL_S, GL_EYE_PLANE, planuri[plan]);
    }

    glPushMatrix();
    glRotatef(45.0, 0.0, 0.0, 1.0);
    switch (obiect) {
    case 0:
        glFrontFace(GL_CW);      /* ceainicul aux are fetele in sens orar */
        auxSolidTeapot(2.0);
        glFrontFace(GL_CCW);
        break;
    case 1:
        auxSolidSphere(2.0);
        break;
    case 2:
        auxSolidCube(2.5);
        break;
    default:
        auxSolidTorus(0.6, 1.8);
        break;
    }
    glRotatef(rotx, 1.0, 0.0, 0.0);
    glRotatef(roty, 0.0, 1.0, 0.0);
    glPopMatrix();
    glFlush();

}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-3.5, 3.5, -3.5 * (GLfloat) h / (GLfloat) w,
                3.5 * (GLfloat) h / (GLfloat) w, -3.5, 3.5);
    else
        glOrtho(-3.5 * (GLfloat) w / (GLfloat) h,
                3.5 * (GLfloat) w / (GLfloat) h, -3.5, 3.5, -3.5, 3.5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Texgen");
    myinit();
    auxKeyFunc(AUX_p, SchimbaPlanul);
    auxKeyFunc(AUX_e, SchimbaSolidar);
    auxKeyFunc(AUX_c, SchimbaCulorile);
    auxKeyFunc(AUX_o, SchimbaObiectul);
    auxKeyFunc(AUX_UP, RotSus);
    auxKeyFunc(AUX_DOWN, RotJos);
    auxKeyFunc(AUX_LEFT, RotStanga);
    auxKeyFunc(AUX_RIGHT, RotDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
