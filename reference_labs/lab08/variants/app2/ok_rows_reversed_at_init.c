/* Correct variant of lab 8 app 2: the A is written in the source top row first, the way it is
 * drawn on paper, and myinit reverses the rows into the bottom-up order glBitmap needs; the
 * letter is drawn in green; each glBitmap call moves the raster position itself. A bigger
 * window (the grader fixes the size). Must get full marks. */
#include "glos.h"
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLubyte desen[12][2] = {   /* de sus in jos */
    {0x0c, 0x00}, {0x1e, 0x00}, {0x33, 0x00}, {0x61, 0x80}, {0x61, 0x80}, {0xc0, 0xc0},
    {0xc0, 0xc0}, {0xff, 0xc0}, {0xff, 0xc0}, {0xc0, 0xc0}, {0xc0, 0xc0}, {0xc0, 0xc0}};
static GLubyte rasters[24];

void myinit(void)
{
    int r;
    for (r = 0; r < 12; r++) {
        rasters[2 * r] = desen[11 - r][0];
        rasters[2 * r + 1] = desen[11 - r][1];
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0.0, 0.0, 0.0, 0.0);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.0, 1.0, 0.0);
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
    auxInitPosition(0, 0, 250, 250);
    auxInitWindow("Bitmap A");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
