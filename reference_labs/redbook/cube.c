/*
 *  cube.c
 *  This program demonstrates a single modeling transformation,
 *  glScalef() and a single viewing transformation, glTranslatef().
 *  The projection transformation is glFrustum().
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 1.0, 1.0);
    glLoadIdentity();               /* clear the matrix */
    glTranslatef(0.0, 0.0, -5.0);   /* viewing transformation */
    glScalef(1.0, 2.0, 1.0);        /* modeling transformation */
    auxWireCube(1.0);               /* draw the cube */
    glFlush();
}

void myinit(void)
{
    glShadeModel(GL_FLAT);
}

void myReshape(GLsizei w, GLsizei h)
{
    glMatrixMode(GL_PROJECTION);    /* prepare for and then */
    glLoadIdentity();               /* define the projection */
    glFrustum(-1.0, 1.0, -1.0, 1.0, /* transformation */
              1.5, 20.0);
    glMatrixMode(GL_MODELVIEW);     /* back to modelview matrix */
    glViewport(0, 0, w, h);         /* define the viewport */
}

/*  Main Loop
 *  Open window with initial window size, title bar,
 *  RGBA display mode, and handle input events.
 */
int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Perspective 3-D Cube");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
