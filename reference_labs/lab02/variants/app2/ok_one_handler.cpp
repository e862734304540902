// Correct variant of lab 2 app 2 as a C++ file: void main, <GL\glaux.h>, one mouse handler
// registered for both buttons that reads which button from AUX_MOUSESTATUS, glRotated with a
// double angle, a step of 30 degrees. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static double x = 0, alfa = 0;
const double PAS = 30.0;

void CALLBACK MutaStanga() { x -= 10; }
void CALLBACK MutaDreapta() { x += 10; }

void CALLBACK roteste(AUX_EVENTREC *event)
{
    if (event->data[AUX_MOUSESTATUS] == AUX_LEFTBUTTON)
        alfa += PAS;
    else if (event->data[AUX_MOUSESTATUS] == AUX_RIGHTBUTTON)
        alfa -= PAS;
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslated(x, 0, 0);
    glRotated(alfa, 0, 0, 1);
    glColor3f(1, 0, 0);
    glBegin(GL_QUADS);
    glVertex2f(100, 100);
    glVertex2f(20, 100);
    glVertex2f(20, 20);
    glVertex2f(100, 20);
    glEnd();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    GLfloat r = (GLfloat)w / (GLfloat)h;
    if (w <= h)
        glOrtho(-160.0, 160.0, -160.0 / r, 160.0 / r, -10.0, 10.0);
    else
        glOrtho(-160.0 * r, 160.0 * r, -160.0, 160.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 200);
    auxInitWindow("Un patrat");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    auxKeyFunc(AUX_LEFT, MutaStanga);
    auxKeyFunc(AUX_RIGHT, MutaDreapta);
    auxMouseFunc(AUX_LEFTBUTTON, AUX_MOUSEDOWN, roteste);
    auxMouseFunc(AUX_RIGHTBUTTON, AUX_MOUSEDOWN, roteste);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
