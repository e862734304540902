/* Buggy variant of lab 10 app 4: the texture is loaded, but 2D texturing is never enabled
 * (glEnable(GL_TEXTURE_2D) left out): the teapot is drawn in its grey material only.
 * Must lose texture_on. */
/*
 * Laborator 10, Aplicatia 4: ceainicul din aplicatia 3 texturat cu textura
 * din covor.bmp (din incarcare_textura.c). Coordonatele s si t se genereaza
 * automat (GL_OBJECT_LINEAR), textura fiind 2D. Sagetile rotesc ceainicul.
 */
#include "glos.h"

#include <stdio.h>
#include <stdlib.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLfloat splan[] = { 0.5, 0.0, 0.0, 0.5 };
static GLfloat tplan[] = { 0.0, 0.5, 0.0, 0.5 };
static GLfloat rotx = 0.0, roty = 0.0;

void CALLBACK RotSus(void) { rotx -= 15.0; }
void CALLBACK RotJos(void) { rotx += 15.0; }
void CALLBACK RotStanga(void) { roty -= 15.0; }
void CALLBACK RotDreapta(void) { roty += 15.0; }

void myinit(void)
{
    AUX_RGBImageRec *imagine;

    glClearColor(0.0, 0.0, 0.0, 0.0);
    imagine = auxDIBImageLoad(".\\covor.bmp");
    if (imagine == NULL) {
        printf("nu s-a putut incarca covor.bmp\n");
        exit(1);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, 3, imagine->sizeX, imagine->sizeY, 0,
                 GL_RGB, GL_UNSIGNED_BYTE, imagine->data);
    free(imagine->data);
    free(imagine);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, splan);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, tplan);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);


    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glFrontFace(GL_CW);
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(rotx, 1.0, 0.0, 0.0);
    glRotatef(roty, 0.0, 1.0, 0.0);
    auxSolidTeapot(2.0);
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
    auxInitWindow("Ceainic cu textura BMP");
    myinit();
    auxKeyFunc(AUX_UP, RotSus);
    auxKeyFunc(AUX_DOWN, RotJos);
    auxKeyFunc(AUX_LEFT, RotStanga);
    auxKeyFunc(AUX_RIGHT, RotDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
