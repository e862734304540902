/* Buggy variant of lab 10 app 4: texgen.c with covor.bmp loaded as a 2D texture, but the 1D stripes
 * stay enabled and GL_TEXTURE_2D is never enabled: the teapot still shows the red and green
 * stripes. Must lose texture_on. */
/*
 * texgen.c
 * O textura 1D (32 de texeli, 3 octeti pe texel: 5 rosii si 27 verzi) este
 * mapata pe un ceainic cu generarea automata a coordonatelor de texturare
 * (GL_OBJECT_LINEAR). Textura apare ca dungi; modul GL_MODULATE pastreaza
 * iluminarea.
 */
/* Reconstruction after the first-edition Programming Guide's texgen.c (see README). */
#include "glos.h"

#include <stdlib.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

#define stripeImageWidth 32
GLubyte stripeImage[3 * stripeImageWidth];

void makeStripeImage(void)
{
    int j;

    for (j = 0; j < stripeImageWidth; j++) {
        stripeImage[3 * j] = (j <= 4) ? 255 : 0;
        stripeImage[3 * j + 1] = (j > 4) ? 255 : 0;
        stripeImage[3 * j + 2] = 0;
    }
}

/* parametrii pentru glTexGen */
GLfloat sgenparams[] = { 1.0, 1.0, 1.0, 0.0 };

void myinit(void)
{
    AUX_RGBImageRec *imagine;

    glClearColor(0.0, 0.0, 0.0, 0.0);

    makeStripeImage();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage1D(GL_TEXTURE_1D, 0, 3, stripeImageWidth, 0,
                 GL_RGB, GL_UNSIGNED_BYTE, stripeImage);
    imagine = auxDIBImageLoad("covor.bmp");
    glTexImage2D(GL_TEXTURE_2D, 0, 3, imagine->sizeX, imagine->sizeY, 0,
                 GL_RGB, GL_UNSIGNED_BYTE, imagine->data);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    free(imagine->data);
    free(imagine);

    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, sgenparams);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_1D);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glFrontFace(GL_CW);
    glCullFace(GL_BACK);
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
    auxInitPosition(0, 0, 256, 256);
    auxInitWindow(argv[0]);
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
