// Correct variant of lab 9 app 1 as a C++ file: void main, <windows.h> and <GL\glaux.h>, the key
// functions change the GL state themselves (glDisable(GL_LIGHT0), glLightModelfv) instead of
// setting flags for display, the light position kept in a struct, and the diffuse colour given
// through GL_COLOR_MATERIAL with glColor (starting from teaamb.c's default 0.8 grey).
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

struct Sursa { GLfloat pos[4]; } sursa = { { 1.0f, 0.0f, 0.0f, 0.0f } };
GLfloat difuza[3] = { 0.8f, 0.8f, 0.8f };

void CALLBACK DoarAmbient() { glDisable(GL_LIGHT0); }
void CALLBACK DoarSursa()
{
    GLfloat zero[] = { 0, 0, 0, 1 };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
}
void CALLBACK Stanga() { sursa.pos[0] -= 1.0f; }
void CALLBACK Dreapta() { sursa.pos[0] += 1.0f; }
void CALLBACK Sus() { sursa.pos[1] += 1.0f; }
void CALLBACK Jos() { sursa.pos[1] -= 1.0f; }
void CALLBACK Culoare() { difuza[0] = 1.0f; difuza[1] = 0.6f; difuza[2] = 0.0f; }

void CALLBACK display()
{
    const float y[3] = { 2, 0, -2 };
    const GLfloat amb[3][4] = { { 0.1f, 0.1f, 0.1f, 1 }, { 0.4f, 0.4f, 0.4f, 1 }, { 1, 1, 1, 1 } };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, sursa.pos);
    glColor3fv(difuza);
    for (int i = 0; i < 3; i++) {
        glMaterialfv(GL_FRONT, GL_AMBIENT, amb[i]);
        glMaterialf(GL_FRONT, GL_SHININESS, 40);
        glPushMatrix();
        glTranslatef(0, y[i], 0);
        auxSolidTeapot(1);
        glPopMatrix();
    }
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    float r = w <= h ? (float)h / w : (float)w / h;
    if (w <= h)
        glOrtho(-4, 4, -4 * r, 4 * r, -10, 10);
    else
        glOrtho(-4 * r, 4 * r, -4, 4, -10, 10);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    GLfloat ambient[] = { 0.75f, 0.75f, 0.75f, 1 }, black[] = { 0, 0, 0, 1 };
    GLfloat white[] = { 1, 1, 1, 1 };

    auxInitDisplayMode(AUX_SINGLE | AUX_RGB | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("Ceainice");
    glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glFrontFace(GL_CW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glDepthFunc(GL_LESS);
    glEnable(GL_DEPTH_TEST);
    auxKeyFunc(AUX_a, DoarAmbient);
    auxKeyFunc(AUX_s, DoarSursa);
    auxKeyFunc(AUX_LEFT, Stanga);
    auxKeyFunc(AUX_RIGHT, Dreapta);
    auxKeyFunc(AUX_UP, Sus);
    auxKeyFunc(AUX_DOWN, Jos);
    auxKeyFunc(AUX_d, Culoare);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
