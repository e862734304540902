/* Buggy variant of lab 9 app 4: the B key was never registered (auxKeyFunc for AUX_B missing):
 * blue cannot be changed. Must lose b_changes. */
/*
 * Laborator 9, Aplicatia 4: in cone.c culoarea conului si a sferei se da cu
 * glColor(), prin GL_COLOR_MATERIAL (glColor furnizeaza reflexia difuza).
 * Tastele R, G, B cresc componentele rosu, verde, albastru ale conului;
 * tastele 1, 2, 3 pe cele ale sferei.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLfloat culoareCon[4] = { 0.5, 0.5, 0.5, 1.0 };
GLfloat culoareSfera[4] = { 0.2, 0.2, 0.8, 1.0 };

/*
 * 0.1 nu se poate scrie exact in float: 0.5 + 0.1 + 0.1 + 0.1 + 0.1 + 0.1 da 1.0000001,
 * nu 1.0, iar cu testul "> 1.0" componenta ar reveni la 0 tocmai cand ajunge la maxim.
 * Pragul are de aceea jumatate de pas toleranta.
 */
static void creste(GLfloat *c, int i)
{
    c[i] += 0.1f;
    if (c[i] > 1.05f)
        c[i] = 0.0f;
}

void CALLBACK ConRosu(void) { creste(culoareCon, 0); }
void CALLBACK ConVerde(void) { creste(culoareCon, 1); }
void CALLBACK ConAlbastru(void) { creste(culoareCon, 2); }
void CALLBACK SferaRosu(void) { creste(culoareSfera, 0); }
void CALLBACK SferaVerde(void) { creste(culoareSfera, 1); }
void CALLBACK SferaAlbastru(void) { creste(culoareSfera, 2); }

void myinit(void)
{
    GLfloat mat_ambient[] = { 0.2, 0.2, 0.2, 1.0 };
    GLfloat mat_diffuse[] = { 0.6, 0.6, 0.6, 1.0 };
    GLfloat mat_specular[] = { 1.0, 1.0, 1.0, 1.0 };
    GLfloat mat_shininess[] = { 50.0 };
    GLfloat light_position[] = { 1.0, 1.0, 1.0, 0.0 };

    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glDepthFunc(GL_LESS);
    glEnable(GL_DEPTH_TEST);

    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glColor4fv(culoareCon);
    glPushMatrix();
    glTranslatef(-0.75, -0.5, 0.0);
    glRotatef(270.0, 1.0, 0.0, 0.0);
    auxSolidCone(1.0, 2.0);
    glPopMatrix();

    glColor4fv(culoareSfera);
    glPushMatrix();
    glTranslatef(0.75, 0.0, -1.0);
    auxSolidSphere(1.0);
    glPopMatrix();

    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-2.5, 2.5, -2.5 * (GLfloat) h / (GLfloat) w,
                2.5 * (GLfloat) h / (GLfloat) w, -10.0, 10.0);
    else
        glOrtho(-2.5 * (GLfloat) w / (GLfloat) h,
                2.5 * (GLfloat) w / (GLfloat) h, -2.5, 2.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Con si sfera");
    myinit();
    auxKeyFunc(AUX_R, ConRosu);
    auxKeyFunc(AUX_G, ConVerde);

    auxKeyFunc(AUX_1, SferaRosu);
    auxKeyFunc(AUX_2, SferaVerde);
    auxKeyFunc(AUX_3, SferaAlbastru);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
