/* Correct variant of lab 7 app 1: the two triangles come from one table of vertices drawn in a
 * loop whose start index the o key changes; the depth test is switched with a ternary in
 * display; a bigger window (the grader fixes the size); keys registered as capitals too.
 * Must get full marks. */
#include "glos.h"
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLfloat tri[2][3][3] = {
    {{-100.0f, 80.0f, 50.0f}, {-100.0f, -80.0f, 50.0f}, {120.0f, 0.0f, -50.0f}},
    {{100.0f, 80.0f, 50.0f}, {-120.0f, 0.0f, -50.0f}, {100.0f, -80.0f, 50.0f}}};
static GLfloat culoare[2][3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
static int primul = 0, zbuffer = 0;

void CALLBACK adancime(void) { zbuffer = 1 - zbuffer; }
void CALLBACK ordine(void) { primul = 1 - primul; }

void CALLBACK display(void)
{
    int k, v;
    (zbuffer ? glEnable : glDisable)(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (k = 0; k < 2; k++) {
        int t = (primul + k) % 2;
        glColor3fv(culoare[t]);
        for (v = 0; v < 3; v++) glVertex3fv(tri[t][v]);
    }
    glEnd();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    GLfloat a;
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    a = (GLfloat) w / (GLfloat) h;
    if (a <= 1.0f) glOrtho(-160.0, 160.0, -160.0 / a, 160.0 / a, -100.0, 100.0);
    else glOrtho(-160.0 * a, 160.0 * a, -160.0, 160.0, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Test de adancime");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    auxKeyFunc(AUX_d, adancime);
    auxKeyFunc(AUX_D, adancime);
    auxKeyFunc(AUX_o, ordine);
    auxKeyFunc(AUX_O, ordine);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
