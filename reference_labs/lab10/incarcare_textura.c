/*
 * incarcare_textura.c
 * Doua texturi incarcate din fisiere .bmp cu auxDIBImageLoad si aplicate pe
 * doua dreptunghiuri. Fiecare textura este legata (glBindTexture) inaintea
 * obiectului pe care il texureaza.
 */
/* Reconstruction from the manual's description of lab 10 (see README). */
#include "glos.h"

#include <stdlib.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLuint texturi[2];

void incarcaTextura(GLuint nume, char *fisier)
{
    AUX_RGBImageRec *imagine;

    imagine = auxDIBImageLoad(fisier);
    glBindTexture(GL_TEXTURE_2D, nume);
    glTexImage2D(GL_TEXTURE_2D, 0, 3, imagine->sizeX, imagine->sizeY, 0,
                 GL_RGB, GL_UNSIGNED_BYTE, imagine->data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    free(imagine->data);
    free(imagine);
}

void myinit(void)
{
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, texturi);
    incarcaTextura(texturi[0], "covor.bmp");
    incarcaTextura(texturi[1], "marmura.bmp");
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glEnable(GL_TEXTURE_2D);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glBindTexture(GL_TEXTURE_2D, texturi[0]);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.1, -1.0, 0.0);
    glTexCoord2f(1.0, 0.0); glVertex3f(-0.1, -1.0, 0.0);
    glTexCoord2f(1.0, 1.0); glVertex3f(-0.1, 1.0, 0.0);
    glTexCoord2f(0.0, 1.0); glVertex3f(-2.1, 1.0, 0.0);
    glEnd();

    glBindTexture(GL_TEXTURE_2D, texturi[1]);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0); glVertex3f(0.1, -1.0, 0.0);
    glTexCoord2f(1.0, 0.0); glVertex3f(2.1, -1.0, 0.0);
    glTexCoord2f(1.0, 1.0); glVertex3f(2.1, 1.0, 0.0);
    glTexCoord2f(0.0, 1.0); glVertex3f(0.1, 1.0, 0.0);
    glEnd();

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
    glLoadIdentity();
}

void main(void)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 400, 200);
    auxInitWindow("Incarcare textura");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
