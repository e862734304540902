/* Buggy variant of lab 8 app 2: the A is drawn with GL_LINES in logical units instead of as a
 * bitmap. Must lose bitmap. */
/*
 * Laborator 8, Aplicatia 2: caracterul A ca bitmap, desenat de trei ori.
 * 10 x 12 pixeli, cate 2 octeti pe rand, randurile de jos in sus.
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLubyte rasters[24] = {
    0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0xff, 0xc0, 0xff, 0xc0,
    0xc0, 0xc0, 0xc0, 0xc0, 0x61, 0x80, 0x61, 0x80, 0x33, 0x00,
    0x1e, 0x00, 0x0c, 0x00};

void myinit(void)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0.0, 0.0, 0.0, 0.0);
}

void CALLBACK display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 1.0, 1.0);
    for (i = 0; i < 3; i++) {
        GLfloat x = 20.5f + 12 * i, y = 20.5f;
        glBegin(GL_LINES);
        glVertex2f(x, y); glVertex2f(x + 4.5f, y + 11);
        glVertex2f(x + 4.5f, y + 11); glVertex2f(x + 9, y);
        glVertex2f(x + 2, y + 5); glVertex2f(x + 7, y + 5);
        glEnd();
    }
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
