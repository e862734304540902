/* Correct variant of lab 5 app 3 (spline): taller haystacks, separate knot arrays for u and v,
 * a coarser sampling tolerance, the egg seen from the side (its axis vertical), no keys, no
 * depth test. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLfloat capita[4][4][3];
GLfloat noduriU[8] = {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0};
GLfloat noduriV[8] = {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0};
GLUnurbsObj *theNurb;
static GLfloat rotx = -90.0, roty = 0.0;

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
            capita[i][j][2] = 2.6;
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
    theNurb = gluNewNurbsRenderer();
    gluNurbsProperty(theNurb, GLU_SAMPLING_TOLERANCE, 40.0);
    gluNurbsProperty(theNurb, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON);
}

void deseneazaCapita(void)
{
    gluBeginSurface(theNurb);
    gluNurbsSurface(theNurb, 8, noduriU, 8, noduriV, 4 * 3, 3,
                    &capita[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(theNurb);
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
    deseneazaCapita();
    glPopMatrix();
    /* capita de jos, oglindita si mai turtita */
    glColor3f(1.0, 0.5, 0.0);
    glPushMatrix();
    glScalef(1.0, 1.0, -0.8);
    deseneazaCapita();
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
    auxInitWindow("Ou spline");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
