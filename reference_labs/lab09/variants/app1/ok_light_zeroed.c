/* Correct variant of lab 9 app 1, written differently from the reference: key a zeroes the
 * source's diffuse and specular components (instead of glDisable(GL_LIGHT0)), key s zeroes the
 * materials' ambient reflection (instead of the global ambient light), the arrows rotate the
 * light direction by 20 degrees, d cycles the diffuse colour between green and blue, other
 * names and another window. Must get full marks. */
#include "glos.h"

#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int faraSursa = 0, faraAmbient = 0, culoare = 0;
static float unghiY = 0.0f, unghiX = 0.0f;

void CALLBACK tastaA(void) { faraSursa = 1; }
void CALLBACK tastaS(void) { faraAmbient = 1; }
void CALLBACK tastaD(void) { culoare = culoare == 1 ? 2 : 1; }
void CALLBACK stanga(void) { unghiY += 20.0f; }
void CALLBACK dreapta(void) { unghiY -= 20.0f; }
void CALLBACK sus(void) { unghiX -= 20.0f; }
void CALLBACK jos(void) { unghiX += 20.0f; }

static void ceainic(float y, float ambient)
{
    GLfloat a[4];
    a[0] = a[1] = a[2] = faraAmbient ? 0.0f : ambient;
    a[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT, a);
    glPushMatrix();
    glTranslatef(0.0f, y, 0.0f);
    auxSolidTeapot(1.0);
    glPopMatrix();
}

void CALLBACK deseneaza(void)
{
    GLfloat alb[] = { 1.0f, 1.0f, 1.0f, 1.0f }, negru[] = { 0.0f, 0.0f, 0.0f, 1.0f };
    GLfloat directie[] = { 1.0f, 0.0f, 0.0f, 0.0f };
    GLfloat difuze[3][4] = { { 0.8f, 0.8f, 0.8f, 1.0f }, { 0.1f, 0.7f, 0.2f, 1.0f },
                             { 0.2f, 0.3f, 0.9f, 1.0f } };

    glLightfv(GL_LIGHT0, GL_DIFFUSE, faraSursa ? negru : alb);
    glLightfv(GL_LIGHT0, GL_SPECULAR, faraSursa ? negru : alb);
    glPushMatrix();
    glRotatef(unghiY, 0.0f, 1.0f, 0.0f);
    glRotatef(unghiX, 1.0f, 0.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, directie);
    glPopMatrix();

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, difuze[culoare]);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    ceainic(2.0f, 0.1f);
    ceainic(0.0f, 0.4f);
    ceainic(-2.0f, 1.0f);
    glFlush();
}

void CALLBACK redimensioneaza(GLsizei w, GLsizei h)
{
    if (h == 0) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-4.0, 4.0, -4.0 * h / w, 4.0 * h / w, -10.0, 10.0);
    else
        glOrtho(-4.0 * w / h, 4.0 * w / h, -4.0, 4.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char** argv)
{
    GLfloat ambientGlobal[] = { 0.75f, 0.75f, 0.75f, 1.0f };
    GLfloat negru[] = { 0.0f, 0.0f, 0.0f, 1.0f };

    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(50, 50, 400, 400);
    auxInitWindow("Aplicatia 1 - ceainice");
    glLightfv(GL_LIGHT0, GL_AMBIENT, negru);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambientGlobal);
    glFrontFace(GL_CW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    auxKeyFunc(AUX_a, tastaA);
    auxKeyFunc(AUX_s, tastaS);
    auxKeyFunc(AUX_d, tastaD);
    auxKeyFunc(AUX_LEFT, stanga);
    auxKeyFunc(AUX_RIGHT, dreapta);
    auxKeyFunc(AUX_UP, sus);
    auxKeyFunc(AUX_DOWN, jos);
    auxReshapeFunc(redimensioneaza);
    auxMainLoop(deseneaza);
    return 0;
}
