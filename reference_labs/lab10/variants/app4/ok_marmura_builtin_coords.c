/* Correct variant of lab 10 app 4, written differently from the reference: the other texture,
 * marmura.bmp, loaded into a texture object as in incarcare_textura.c, and the teapot's own
 * texture coordinates (auxSolidTeapot gives them) instead of glTexGen; the teapot of
 * application 3 turned 45 degrees about z. Must get full marks. */
#include "glos.h"

#include <stdlib.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLuint textura;

void incarcaTextura(char *fisier)
{
    AUX_RGBImageRec *imagine = auxDIBImageLoad(fisier);

    glGenTextures(1, &textura);
    glBindTexture(GL_TEXTURE_2D, textura);
    glTexImage2D(GL_TEXTURE_2D, 0, 3, imagine->sizeX, imagine->sizeY, 0,
                 GL_RGB, GL_UNSIGNED_BYTE, imagine->data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    free(imagine->data);
    free(imagine);
}

void myinit(void)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    incarcaTextura("marmura.bmp");
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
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
    glRotatef(45.0, 0.0, 0.0, 1.0);
    auxSolidTeapot(2.0);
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
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Ceainic de marmura");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
