// Correct variant of lab 9 app 2 as a C++ file: void main, <GL\glaux.h>, the materials in a small
// struct set with GL_AMBIENT_AND_DIFFUSE, a magenta cone and a light blue sphere, the sphere drawn
// first. Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

struct Material {
    GLfloat culoare[4];
    void aplica() const { glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, culoare); }
};

const Material magenta = { { 0.8f, 0.1f, 0.7f, 1.0f } };
const Material bleu = { { 0.3f, 0.7f, 1.0f, 1.0f } };

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    bleu.aplica();
    glPushMatrix();
    glTranslatef(0.75f, 0.0f, -1.0f);
    auxSolidSphere(1.0);
    glPopMatrix();
    magenta.aplica();
    glPushMatrix();
    glTranslatef(-0.75f, -0.5f, 0.0f);
    glRotatef(270.0f, 1.0f, 0.0f, 0.0f);
    auxSolidCone(1.0, 2.0);
    glPopMatrix();
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double r = w <= h ? (double)h / w : (double)w / h;
    if (w <= h)
        glOrtho(-2.5, 2.5, -2.5 * r, 2.5 * r, -10, 10);
    else
        glOrtho(-2.5 * r, 2.5 * r, -2.5, 2.5, -10, 10);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    const GLfloat specular[] = { 1, 1, 1, 1 };
    const GLfloat position[] = { 1, 1, 1, 0 };

    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 400, 400);
    auxInitWindow("Con si sfera colorate");
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 50);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
