// Correct variant of lab 10 app 4 as a C++ file: void main, <GL\glaux.h>, covor.bmp loaded by a
// helper that checks for NULL, the coordinates s and t generated with GL_SPHERE_MAP (the texture
// reflected on the teapot) instead of planes, linear filters. Must get full marks.
#include <windows.h>
#include <stdio.h>
#include <stdlib.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static bool loadTexture(const char* name)
{
    AUX_RGBImageRec* img = auxDIBImageLoad(name);
    if (!img) {
        printf("cannot load %s\n", name);
        return false;
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, img->sizeX, img->sizeY, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 img->data);
    free(img->data);
    free(img);
    return true;
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFrontFace(GL_CW);
    auxSolidTeapot(2.0);
    glFrontFace(GL_CCW);
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double r = w <= h ? (double)h / w : (double)w / h;
    if (w <= h) glOrtho(-3.5, 3.5, -3.5 * r, 3.5 * r, -3.5, 3.5);
    else glOrtho(-3.5 * r, 3.5 * r, -3.5, 3.5, -3.5, 3.5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Ceainic cu covor");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (!loadTexture("covor.bmp")) exit(1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glMaterialf(GL_FRONT, GL_SHININESS, 64);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
