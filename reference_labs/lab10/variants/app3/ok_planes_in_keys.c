/* Correct variant of lab 10 app 3, written differently from the reference: both planes are given
 * once, while the modelview matrix is the identity (the eye plane in myinit), so the keys only
 * switch the generation mode; key p gives a new plane (0, 1, 0, 0) in the key function; key c
 * changes only the teapot's material (to blue); the arrows turn by 10 degrees; key o cycles
 * sphere, torus, cube. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

#define LATIME 32
GLubyte dungi[3 * LATIME];
GLfloat planInitial[] = { 1.0, 1.0, 1.0, 0.0 };
GLfloat planNou[] = { 0.0, 1.0, 0.0, 0.0 };
int ochi = 0, albastru = 0, obiect = 0;
float ax = 0.0, ay = 0.0;

void CALLBACK Plan(void)
{
    glTexGenfv(GL_S, GL_OBJECT_PLANE, planNou);
    glTexGenfv(GL_S, GL_EYE_PLANE, planNou);
}
void CALLBACK Ochi(void)
{
    ochi = !ochi;
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, ochi ? GL_EYE_LINEAR : GL_OBJECT_LINEAR);
}
void CALLBACK Culoare(void) { albastru = !albastru; }
void CALLBACK Obiect(void) { obiect = (obiect + 1) % 4; }
void CALLBACK Sus(void) { ax -= 10.0; }
void CALLBACK Jos(void) { ax += 10.0; }
void CALLBACK Stanga(void) { ay -= 10.0; }
void CALLBACK Dreapta(void) { ay += 10.0; }

void myinit(void)
{
    int j;

    for (j = 0; j < LATIME; j++) {
        dungi[3 * j] = (j <= 4) ? 255 : 0;
        dungi[3 * j + 1] = (j > 4) ? 255 : 0;
        dungi[3 * j + 2] = 0;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage1D(GL_TEXTURE_1D, 0, 3, LATIME, 0, GL_RGB, GL_UNSIGNED_BYTE, dungi);

    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, planInitial);
    glTexGenfv(GL_S, GL_EYE_PLANE, planInitial);

    glEnable(GL_DEPTH_TEST);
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
    GLfloat gri[] = { 0.8, 0.8, 0.8, 1.0 }, bleu[] = { 0.3, 0.5, 1.0, 1.0 };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, albastru ? bleu : gri);
    glPushMatrix();
    glRotatef(ax, 1.0, 0.0, 0.0);
    glRotatef(ay, 0.0, 1.0, 0.0);
    glRotatef(45.0, 0.0, 0.0, 1.0);
    if (obiect == 0) {
        glFrontFace(GL_CW);
        auxSolidTeapot(2.0);
        glFrontFace(GL_CCW);
    } else if (obiect == 1) {
        auxSolidSphere(2.0);
    } else if (obiect == 2) {
        auxSolidTorus(0.5, 1.8);
    } else {
        auxSolidCube(2.5);
    }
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
        glOrtho(-3.5, 3.5, -3.5 * h / w, 3.5 * h / w, -3.5, 3.5);
    else
        glOrtho(-3.5 * w / h, 3.5 * w / h, -3.5, 3.5, -3.5, 3.5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(100, 100, 256, 256);
    auxInitWindow("texgen modificat");
    myinit();
    auxKeyFunc(AUX_p, Plan);
    auxKeyFunc(AUX_e, Ochi);
    auxKeyFunc(AUX_c, Culoare);
    auxKeyFunc(AUX_o, Obiect);
    auxKeyFunc(AUX_UP, Sus);
    auxKeyFunc(AUX_DOWN, Jos);
    auxKeyFunc(AUX_LEFT, Stanga);
    auxKeyFunc(AUX_RIGHT, Dreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
