/* Buggy variant of lab 11 app 2: glDepthMask(GL_TRUE) is missing after the cube: the z-buffer
 * stays read-only, so the next glClear no longer clears it and the views after a click come out
 * wrong. Must lose depth_mask and click_back. */
/*
 * Laborator 11, Aplicatia 2: o sfera opaca in spatele unui cub transparent.
 * Sfera se deseneaza prima, cu testul de adancime; cubul se deseneaza apoi
 * transparent, cu scrierea in buffer-ul de adancime blocata (glDepthMask).
 * Butonul stang al mouse-ului arata scena din spate: cubul ajunge in spatele
 * sferei si este ascuns de ea acolo unde se suprapun.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int dinSpate = 0;

void CALLBACK SchimbaVederea(AUX_EVENTREC *event)
{
    dinSpate = !dinSpate;
}

void myinit(void)
{
    GLfloat position[] = { 0.5, 1.0, 1.0, 0.0 };

    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glClearColor(0.0, 0.0, 0.0, 0.0);
}

void CALLBACK display(void)
{
    GLfloat sfera[] = { 0.9, 0.2, 0.1, 1.0 };
    GLfloat cub[] = { 0.2, 0.5, 1.0, 0.4 };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    if (dinSpate)
        glRotatef(180.0, 0.0, 1.0, 0.0);

    /* obiectul opac */
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sfera);
    glPushMatrix();
    glTranslatef(0.0, 0.0, -1.0);
    auxSolidSphere(0.8);
    glPopMatrix();

    /* obiectul transparent, fara scriere in z-buffer */
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, cub);
    glPushMatrix();
    glTranslatef(0.0, 0.0, 1.0);
    glRotatef(30.0, 1.0, 1.0, 0.0);
    auxSolidCube(1.2);
    glPopMatrix();
    glDisable(GL_BLEND);


    glPopMatrix();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -7.0);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 400, 400);
    auxInitWindow("Transparenta");
    myinit();
    auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEDOWN, SchimbaVederea);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
