/* Correct variant of lab 9 app 2, written differently from the reference: the colours come from
 * glColor through GL_COLOR_MATERIAL (GL_AMBIENT_AND_DIFFUSE), a green cone and a yellow sphere,
 * the objects drawn by two functions, another window position. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

void con(void)
{
    glColor3f(0.1f, 0.7f, 0.2f);
    glPushMatrix();
    glTranslatef(-0.75f, -0.5f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    auxSolidCone(1.0, 2.0);
    glPopMatrix();
}

void sfera(void)
{
    glColor3f(0.9f, 0.8f, 0.1f);
    glPushMatrix();
    glTranslatef(0.75f, 0.0f, -1.0f);
    auxSolidSphere(1.0);
    glPopMatrix();
}

void myinit(void)
{
    GLfloat specular[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    GLfloat pozitie[] = { 1.0f, 1.0f, 1.0f, 0.0f };

    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, pozitie);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    con();
    sfera();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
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
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(200, 100, 500, 500);
    auxInitWindow("Con verde si sfera galbena");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
