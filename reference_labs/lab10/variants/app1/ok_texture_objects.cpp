// Correct variant of lab 10 app 1 as a C++ file: void main, <GL\glaux.h>, three texture objects
// made once (glGenTextures), one per wrap setting, and the keys only choose which one is bound.
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static GLubyte image[64][64][3];
static GLuint tex[3];
static int current = 0;

void CALLBACK keyC() { current = 0; }
void CALLBACK keyR() { current = 1; }
void CALLBACK keyS() { current = 2; }

static void makeTexture(GLuint name, GLint s, GLint t)
{
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, 3, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, image);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, s);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, t);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
}

static void quad(float x0, float x1, float z1)
{
    glTexCoord2f(0, 0); glVertex3f(x0, -1, 0);
    glTexCoord2f(0, 3); glVertex3f(x0, 1, 0);
    glTexCoord2f(3, 3); glVertex3f(x1, 1, z1);
    glTexCoord2f(3, 0); glVertex3f(x1, -1, z1);
}

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBindTexture(GL_TEXTURE_2D, tex[current]);
    glBegin(GL_QUADS);
    quad(-2.0f, 0.0f, 0.0f);
    quad(1.0f, 2.41421f, -1.41421f);
    glEnd();
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60, (double)w / h, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3.6f);
}

void main()
{
    for (int i = 0; i < 64; i++)
        for (int j = 0; j < 64; j++) {
            GLubyte c = ((((i & 0x8) == 0) ^ ((j & 0x8) == 0))) * 255;
            image[i][j][0] = image[i][j][1] = image[i][j][2] = c;
        }
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("clamp / repeat");
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(3, tex);
    makeTexture(tex[0], GL_CLAMP, GL_CLAMP);
    makeTexture(tex[1], GL_REPEAT, GL_REPEAT);
    makeTexture(tex[2], GL_REPEAT, GL_CLAMP);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glEnable(GL_TEXTURE_2D);
    glShadeModel(GL_FLAT);
    auxKeyFunc(AUX_c, keyC);
    auxKeyFunc(AUX_r, keyR);
    auxKeyFunc(AUX_s, keyS);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
