/* Correct variant of lab 3 app 1, written differently from the reference: a switch on the mode
 * inside display(), a radius of 120, glVertex2d, red, the default point size, GL_LINE_STRIP
 * closed by repeating the first point (361 vertices), the key handler named differently.
 * Must get full marks. */
#include "glos.h"

#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int tip = 0;

void CALLBACK urmatoarea(void)
{
    tip++;
    if (tip > 2) tip = 0;
}

static void cerc(GLenum primitiva, int n)
{
    int i;
    glBegin(primitiva);
    for (i = 0; i < n; i++)
        glVertex2d(120.0 * cos(i * 3.14159265358979 / 180.0), 120.0 * sin(i * 3.14159265358979 / 180.0));
    glEnd();
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glColor3f(1.0, 0.0, 0.0);
    switch (tip) {
    case 0: cerc(GL_POINTS, 360); break;
    case 1: cerc(GL_LINE_STRIP, 361); break;
    default: cerc(GL_POLYGON, 360); break;
    }
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-160.0, 160.0, -160.0 * (GLfloat)h / (GLfloat)w,
                160.0 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 200);
    auxInitWindow("Cerc");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    auxKeyFunc(AUX_SPACE, urmatoarea);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
