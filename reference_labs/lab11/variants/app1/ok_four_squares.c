/* Correct variant of lab 11 app 1, written differently from the reference: four separate squares
 * (two drawn twice) as GL_QUADS instead of two half-window rectangles, the window coordinates
 * 0..2 instead of 0..1, key f steps through three other pairs of table 1.
 * Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLenum sursa[4] = { GL_SRC_ALPHA, GL_ONE, GL_SRC_ALPHA, GL_ONE_MINUS_DST_COLOR };
static GLenum destinatie[4] = { GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE, GL_ZERO };
static int k = 0;

void CALLBACK urmatoarea(void) { k = (k + 1) % 4; }

static void patrat(float x, float y, float r, float g)
{
    glColor4f(r, g, 0.0f, 0.75f);
    glBegin(GL_QUADS);
    glVertex2f(x, y);
    glVertex2f(x + 1.0f, y);
    glVertex2f(x + 1.0f, y + 1.0f);
    glVertex2f(x, y + 1.0f);
    glEnd();
}

void CALLBACK deseneaza(void)
{
    glBlendFunc(sursa[k], destinatie[k]);
    glClear(GL_COLOR_BUFFER_BIT);
    patrat(0.0f, 1.0f, 1.0f, 0.0f);     /* stanga-sus: rosu */
    patrat(1.0f, 0.0f, 0.0f, 1.0f);     /* dreapta-jos: verde */
    patrat(0.0f, 0.0f, 1.0f, 0.0f);     /* stanga-jos: rosu, apoi verde */
    patrat(0.0f, 0.0f, 0.0f, 1.0f);
    patrat(1.0f, 1.0f, 0.0f, 1.0f);     /* dreapta-sus: verde, apoi rosu */
    patrat(1.0f, 1.0f, 1.0f, 0.0f);
    glFlush();
}

void CALLBACK redim(GLsizei w, GLsizei h)
{
    if (h == 0) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        gluOrtho2D(0.0, 2.0, 0.0, 2.0 * h / w);
    else
        gluOrtho2D(0.0, 2.0 * w / h, 0.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA);
    auxInitPosition(100, 100, 400, 400);
    auxInitWindow("Patru patrate");
    glEnable(GL_BLEND);
    glShadeModel(GL_FLAT);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    auxKeyFunc(AUX_f, urmatoarea);
    auxReshapeFunc(redim);
    auxMainLoop(deseneaza);
    return 0;
}
