// Correct variant of lab 8 app 2 as a C++ file: void main, <GL\glaux.h>, an A of its own design
// (9 pixels wide, a one-pixel apex, the bar lower), 2 bytes per row, rows from the bottom up,
// three copies from a loop. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

GLubyte literaA[24] = {
    0xc1, 0x80,  // randul de jos: picioarele
    0xc1, 0x80,
    0xc1, 0x80,
    0xff, 0x80,  // bara
    0xff, 0x80,
    0xc1, 0x80,
    0x63, 0x00,
    0x63, 0x00,
    0x36, 0x00,
    0x36, 0x00,
    0x1c, 0x00,
    0x08, 0x00}; // varful

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glRasterPos2i(20, 20);
    for (int i = 0; i < 3; i++)
        glBitmap(9, 12, 0, 0, 12, 0, literaA);
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(300, 300, 100, 100);
    auxInitWindow("Litera A");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0, 0, 0, 0);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
