// Correct variant of lab 10 app 2 as a C++ file: void main, <GL\glaux.h>, a texture object, the
// levels allocated with new[] in a loop, the translation done in the reshape after
// glLoadIdentity instead of in myinit, the filter kept in a table indexed by the key.
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static GLuint tex;
static const GLint filters[3] = { GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST };
static int chosen = 0;

void CALLBACK keyM() { chosen = 0; }
void CALLBACK keyL() { chosen = 1; }
void CALLBACK keyF() { chosen = 2; }

static void buildLevels()
{
    const unsigned char rgb[6][3] = { { 255, 255, 0 }, { 255, 0, 255 }, { 255, 0, 0 },
                                      { 0, 255, 0 },   { 0, 0, 255 },   { 255, 255, 255 } };
    for (int level = 0, size = 32; size >= 1; level++, size /= 2) {
        unsigned char* data = new unsigned char[size * size * 3];
        for (int i = 0; i < size * size; i++)
            for (int c = 0; c < 3; c++) data[3 * i + c] = rgb[level][c];
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, data);
        delete[] data;
    }
}

void CALLBACK display()
{
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[chosen]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-2, -1, 0);
    glTexCoord2f(0, 8); glVertex3f(-2, 1, 0);
    glTexCoord2f(8, 8); glVertex3f(2000, 1, -6000);
    glTexCoord2f(8, 0); glVertex3f(2000, -1, -6000);
    glEnd();
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60, (double)w / h, 1, 30000);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3.6f);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 500, 500);
    auxInitWindow("mipmap");
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    buildLevels();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glEnable(GL_TEXTURE_2D);
    auxKeyFunc(AUX_m, keyM);
    auxKeyFunc(AUX_l, keyL);
    auxKeyFunc(AUX_f, keyF);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
