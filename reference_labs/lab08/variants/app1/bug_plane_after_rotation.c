/* Buggy variant of lab 8 app 1: the plane is given after glRotatef(90, 1, 0, 0), so it is
 * horizontal in the sphere's own frame, which the rotation turned: the cut is vertical, the
 * front or back half instead of the upper or lower cap. Must lose upper_cap, lower_cap and
 * upper_again. */
/*
 * Laborator 8, Aplicatia 1: sfera taiata in jumatate de un singur plan
 * orizontal de decupare. Tasta s: calota superioara (y >= 0);
 * tasta i: calota inferioara (coeficientii inmultiti cu -1).
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static int superioara = 1;

void CALLBACK CalotaSuperioara(void) { superioara = 1; }
void CALLBACK CalotaInferioara(void) { superioara = 0; }

void CALLBACK display(void)
{
    GLdouble sus[4] = {0.0, 1.0, 0.0, 0.0};    /* y >= 0 */
    GLdouble jos[4] = {0.0, -1.0, 0.0, 0.0};   /* y <= 0 */

    glClear(GL_COLOR_BUFFER_BIT);

    glColor3f(1.0, 1.0, 1.0);
    glPushMatrix();
    glTranslatef(0.0, 0.0, -5.0);

    glRotatef(90.0, 1.0, 0.0, 0.0);
    glClipPlane(GL_CLIP_PLANE0, superioara ? sus : jos);
    glEnable(GL_CLIP_PLANE0);
    auxWireSphere(1.0);
    glPopMatrix();
    glFlush();
}

void myinit(void)
{
    glShadeModel(GL_FLAT);
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Decupare - calote");
    myinit();
    auxKeyFunc(AUX_s, CalotaSuperioara);
    auxKeyFunc(AUX_i, CalotaInferioara);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
