/* Correct variant of lab 2 app 3 (isotropic), written differently from the reference: a wire
 * cube instead of the sphere, the w/h ratio computed once as a double, a deeper z range, the
 * square drawn with glRectf, another window position. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLfloat x = 0;

void CALLBACK MutaStanga(void) { x -= 10; }
void CALLBACK MutaDreapta(void) { x += 10; }

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(x, 0.0, 0.0);
    glColor3f(1.0, 0.0, 0.0);
    glRectf(20.0, 20.0, 100.0, 100.0);
    glColor3f(0.0, 0.6, 0.0);
    glRotatef(30.0, 1.0, 1.0, 0.0);
    auxWireCube(80.0);
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    double r;
    if (h == 0) h = 1;
    r = (double)w / (double)h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (r <= 1.0)
        glOrtho(-160.0, 160.0, -160.0 / r, 160.0 / r, -200.0, 200.0);
    else
        glOrtho(-160.0 * r, 160.0 * r, -160.0, 160.0, -200.0, 200.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(200, 100, 400, 400);
    auxInitWindow("Izotrop");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    auxKeyFunc(AUX_LEFT, MutaStanga);
    auxKeyFunc(AUX_RIGHT, MutaDreapta);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
