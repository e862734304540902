/* Correct variant of lab 4 app 1, written differently from the reference: GLU_SILHOUETTE,
 * a perspective view (gluPerspective, the sphere pushed back by glTranslatef, near and far
 * planes around it), 30 slices and stacks. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLUquadricObj *q;

void myinit(void)
{
    glClearColor(0.0, 0.0, 0.0, 1.0);
    q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_SILHOUETTE);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -5.0);
    glRotatef(60.0, 1.0, 0.0, 0.0);
    glColor3f(1.0, 1.0, 0.0);
    gluSphere(q, 1.5, 30, 30);
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Sfera");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
