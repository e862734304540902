/* Buggy variant of lab 3 app 1: SchimbaPrimitiva is written but never registered with
 * auxKeyFunc, so SPACE does nothing and only the points are ever drawn.
 * Must lose line_after_space, polygon_after_space and polygon_filled. */
/*
 * Laborator 3, Aplicatia 1: un cerc din 360 de puncte desenat
 * succesiv ca puncte, linie si poligon (tasta SPACE schimba primitiva).
 * Pornit din patrat.c.
 */
#include "glos.h"

#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

#define PI 3.14159265

void myinit(void);
void CALLBACK display(void);
void CALLBACK myReshape(GLsizei w, GLsizei h);
void CALLBACK SchimbaPrimitiva(void);

static int mod = 0;   /* 0 puncte, 1 linie, 2 poligon */
static GLenum primitive[3] = { GL_POINTS, GL_LINE_LOOP, GL_POLYGON };

void myinit(void)
{
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glPointSize(2.0);
}

void CALLBACK SchimbaPrimitiva(void)
{
    mod = (mod + 1) % 3;
}

void CALLBACK display(void)
{
    int i;
    double u;

    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();

    glColor3f(0.0, 0.0, 1.0);
    glBegin(primitive[mod]);
    for (i = 0; i < 360; i++) {
        u = i * PI / 180.0;
        glVertex2f(100.0 * cos(u), 100.0 * sin(u));
    }
    glEnd();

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
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Cerc");
    myinit();
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return(0);
}
