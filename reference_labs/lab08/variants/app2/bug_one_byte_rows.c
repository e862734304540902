/* Buggy variant of lab 8 app 2: one byte per row for a letter 10 pixels wide: glBitmap still
 * reads two bytes per row, so the twelve bytes make a letter of six rows, squashed (the manual:
 * the array needs an even number of bytes across). Must lose letter_height. */
/*
 * Laborator 8, Aplicatia 2: caracterul A ca bitmap, desenat de trei ori.
 * 10 x 12 pixeli, cate 2 octeti pe rand, randurile de jos in sus.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLubyte rasters[24] = {
    0xc1, 0xc1, 0xc1, 0xff, 0xff, 0xc1, 0xc1, 0x63, 0x63, 0x36, 0x1c, 0x08};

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
