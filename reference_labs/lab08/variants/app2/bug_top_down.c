/* Buggy variant of lab 8 app 2: the rows of the A are given from the top down, as it is drawn
 * on paper, but glBitmap reads them from the bottom up: the letter comes out upside down.
 * Must lose narrow_top and legs. */
/*
 * Laborator 8, Aplicatia 2: caracterul A ca bitmap, desenat de trei ori.
 * 10 x 12 pixeli, cate 2 octeti pe rand, randurile de jos in sus.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLubyte rasters[24] = {
    0x0c, 0x00, 0x1e, 0x00, 0x33, 0x00, 0x61, 0x80, 0x61, 0x80,
    0xc0, 0xc0, 0xc0, 0xc0, 0xff, 0xc0, 0xff, 0xc0, 0xc0, 0xc0,
    0xc0, 0xc0, 0xc0, 0xc0};

void myinit(void)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0.0, 0.0, 0.0, 0.0);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 1.0, 1.0);
    glRasterPos2i(20, 20);
    glBitmap(10, 12, 0.0, 0.0, 12.0, 0.0, rasters);
    glBitmap(10, 12, 0.0, 0.0, 12.0, 0.0, rasters);
    glBitmap(10, 12, 0.0, 0.0, 12.0, 0.0, rasters);
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 100, 100);
    auxInitWindow("Bitmap A");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
