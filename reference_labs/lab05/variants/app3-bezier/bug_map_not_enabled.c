/* Buggy variant of lab 5 app 3 (Bezier): the evaluator is set with glMap2f but never enabled
 * (glEnable(GL_MAP2_VERTEX_3) missing): glEvalMesh2 draws nothing. Must lose bezier_surface,
 * one_body and visible. */
/*
 * Laborator 5, Aplicatia 3 (Bezier): un ou din doua suprafete Bezier bicubice
 * in forma de capita. Cele 16 puncte de control pornesc dintr-un patrat plan
 * (de jos in sus, de la stanga la dreapta, cate 4 pe rand); cele 4 din mijloc se
 * ridica intr-un plan paralel, cele de pe margini (fara colturi) se deplaseaza
 * spre exterior ca marginea sa fie aproape un cerc. A doua capita e oglindita.
 * Sagetile rotesc oul.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLfloat capita[4][4][3];
static GLfloat rotx = -60.0, roty = 0.0;

void CALLBACK RotSus(void) { rotx += 15.0; }
void CALLBACK RotJos(void) { rotx -= 15.0; }
void CALLBACK RotStanga(void) { roty -= 15.0; }
void CALLBACK RotDreapta(void) { roty += 15.0; }

void construiesteCapita(void)
{
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            capita[i][j][0] = -1.5 + j;    /* x, de la stanga la dreapta */
            capita[i][j][1] = -1.5 + i;    /* y, de jos in sus */
            capita[i][j][2] = 0.0;
        }
    /* punctele din mijloc: bombeaza suprafata */
    for (i = 1; i < 3; i++)
        for (j = 1; j < 3; j++)
            capita[i][j][2] = 2.0;
    /* punctele de pe margini, fara colturi: spre exterior */
    for (i = 1; i < 3; i++) {
        capita[i][0][0] = -2.2; capita[i][3][0] = 2.2;
        capita[0][i][1] = -2.2; capita[3][i][1] = 2.2;
    }
}

void myinit(void)
{
    glClearColor(0.0, 0.0, 0.0, 1.0);
    construiesteCapita();
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &capita[0][0][0]);
    glMapGrid2f(12, 0.0, 1.0, 12, 0.0, 1.0);
    glEnable(GL_DEPTH_TEST);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(rotx, 1.0, 0.0, 0.0);
    glRotatef(roty, 0.0, 0.0, 1.0);
    /* capita de sus, mai inalta */
    glColor3f(1.0, 1.0, 0.0);
    glPushMatrix();
    glScalef(1.0, 1.0, 1.3);
    glEvalMesh2(GL_LINE, 0, 12, 0, 12);
    glPopMatrix();
    /* capita de jos, oglindita si mai turtita */
    glColor3f(1.0, 0.5, 0.0);
    glPushMatrix();
    glScalef(1.0, 1.0, -0.8);
    glEvalMesh2(GL_LINE, 0, 12, 0, 12);
    glPopMatrix();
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
    glLoadIdentity();
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 400, 400);
    auxInitWindow("Ou Bezier");
    myinit();
    auxKeyFunc(AUX_UP, RotSus);
    auxKeyFunc(AUX_DOWN, RotJos);
    auxKeyFunc(AUX_LEFT, RotStanga);
    auxKeyFunc(AUX_RIGHT, RotDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
