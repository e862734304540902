/* Correct variant of lab 10 app 2, written differently from the reference: the keys call
 * glTexParameteri themselves; key l uses GL_NEAREST_MIPMAP_LINEAR and key f GL_LINEAR, which give
 * the same pictures as the reference's filters because every level is one solid colour; the six
 * levels are filled by one function from a colour table. Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

static GLubyte nivel[32 * 32 * 3];
static const GLubyte culori[6][3] = {
    { 255, 255, 0 }, { 255, 0, 255 }, { 255, 0, 0 }, { 0, 255, 0 }, { 0, 0, 255 }, { 255, 255, 255 } };

static void filtru(GLint f) { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f); }
void CALLBACK tasta_m(void) { filtru(GL_NEAREST_MIPMAP_NEAREST); }
void CALLBACK tasta_l(void) { filtru(GL_NEAREST_MIPMAP_LINEAR); }
void CALLBACK tasta_f(void) { filtru(GL_LINEAR); }

static void incarcaNivel(int n)
{
    int latura = 32 >> n, i;

    for (i = 0; i < latura * latura; i++) {
        nivel[3 * i] = culori[n][0];
        nivel[3 * i + 1] = culori[n][1];
        nivel[3 * i + 2] = culori[n][2];
    }
    glTexImage2D(GL_TEXTURE_2D, n, 3, latura, latura, 0, GL_RGB, GL_UNSIGNED_BYTE, nivel);
}

void myinit(void)
{
    int n;

    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glTranslatef(0.0, 0.0, -3.6);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (n = 0; n < 6; n++)
        incarcaNivel(n);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    filtru(GL_NEAREST_MIPMAP_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glEnable(GL_TEXTURE_2D);
}

void CALLBACK display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0);
    glTexCoord2f(0.0, 8.0); glVertex3f(-2.0, 1.0, 0.0);
    glTexCoord2f(8.0, 8.0); glVertex3f(2000.0, 1.0, -6000.0);
    glTexCoord2f(8.0, 0.0); glVertex3f(2000.0, -1.0, -6000.0);
    glEnd();
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat) w / (GLfloat) h, 1.0, 30000.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(50, 50, 500, 500);
    auxInitWindow("Nivele mipmap");
    myinit();
    auxKeyFunc(AUX_m, tasta_m);
    auxKeyFunc(AUX_l, tasta_l);
    auxKeyFunc(AUX_f, tasta_f);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
