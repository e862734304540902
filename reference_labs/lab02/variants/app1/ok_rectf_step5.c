/* Correct variant of lab 2 app 1, written differently from the reference: glRectf instead of
 * GL_QUADS, a step of 5 units, other names, another window position. Must get full marks. */
#include "glos.h"
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLfloat dx = 0.0f, dy = 0.0f;
#define PAS 5.0f

void CALLBACK stanga(void) { dx -= PAS; }
void CALLBACK dreapta(void) { dx += PAS; }
void CALLBACK sus(void) { dy += PAS; }
void CALLBACK jos(void) { dy -= PAS; }

void CALLBACK deseneaza(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(dx, dy, 0.0f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glRectf(20.0f, 20.0f, 100.0f, 100.0f);
    glFlush();
}

void CALLBACK redimensioneaza(GLsizei w, GLsizei h)
{
    if (h == 0) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-160.0, 160.0, -160.0 * h / w, 160.0 * h / w, -10.0, 10.0);
    else
        glOrtho(-160.0 * w / h, 160.0 * w / h, -160.0, 160.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(100, 150, 300, 200);
    auxInitWindow("Patrat mobil");
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    auxKeyFunc(AUX_UP, sus);
    auxKeyFunc(AUX_DOWN, jos);
    auxKeyFunc(AUX_LEFT, stanga);
    auxKeyFunc(AUX_RIGHT, dreapta);
    auxReshapeFunc(redimensioneaza);
    auxMainLoop(deseneaza);
    return 0;
}
