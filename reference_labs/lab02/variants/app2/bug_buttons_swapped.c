/* Buggy variant of lab 2 app 2: the buttons are swapped: the left one turns the square
 * clockwise, the right one counter-clockwise. Must lose left_rotates_ccw and right_rotates_cw. */
/*
 * Programul afiseaza un patrat pe care il translateaza
 * pe axa x la apasarea sagetilor stanga, dreapta
 * si il roteste cu butoanele mouse-ului (Aplicatia 2)
 */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

void myinit(void);
void CALLBACK display(void);
void CALLBACK myReshape(GLsizei w, GLsizei h);
void CALLBACK MutaStanga(void);
void CALLBACK MutaDreapta(void);
void CALLBACK rot_z_up(AUX_EVENTREC *event);
void CALLBACK rot_z_down(AUX_EVENTREC *event);

static GLfloat x = 0;
static GLfloat alfa = 0;

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
}

void CALLBACK MutaStanga(void)
{
    x = x - 10;
}

void CALLBACK MutaDreapta(void)
{
    x = x + 10;
}

void CALLBACK rot_z_up(AUX_EVENTREC *event)
{
    alfa = alfa - 15;
}

void CALLBACK rot_z_down(AUX_EVENTREC *event)
{
    alfa = alfa + 15;
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);

    glLoadIdentity();
    glTranslatef(x, 0.0, 0.0);
    glRotatef(alfa, 0, 0, 1);

    glBegin(GL_QUADS);
        glColor3f(1.0, 0.0, 0.0);
        glVertex2f(20.0, 20.0);
        glVertex2f(100.0, 20.0);
        glVertex2f(100.0, 100.0);
        glVertex2f(20.0, 100.0);
    glEnd();

    glFlush();
}

/*
void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-160.0, 160.0, -160.0, 160.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}
*/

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
    auxInitWindow("Un patrat");
    myinit();
    auxKeyFunc(AUX_LEFT, MutaStanga);
    auxKeyFunc(AUX_RIGHT, MutaDreapta);
    auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEDOWN, rot_z_up);      // inregistreaza functia callback rot_z_up
    auxMouseFunc(AUX_RIGHTBUTTON, AUX_MOUSEDOWN, rot_z_down);   // inregistreaza functia callback rot_z_down
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
