// Correct variant of lab 10 app 3 as a C++ file: void main, <GL\glaux.h>, texgen.c's culling kept
// (glCullFace with the teapot's clockwise faces), the texture rebuilt by a function taking the two
// colours, the objects in a table of functions, the plane cycled through x, y, z.
// Must get full marks.
#include <windows.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static GLubyte stripe[3 * 32];
static GLfloat planes[3][4] = { { 1, 1, 1, 0 }, { 1, 0, 0, 0 }, { 0, 1, 0, 0 } };
static int plane = 0, mode = 0, palette = 0, shape = 0;
static float rx = 0, ry = 0;

static void loadStripes(const GLubyte a[3], const GLubyte b[3])
{
    for (int j = 0; j < 32; j++)
        for (int c = 0; c < 3; c++) stripe[3 * j + c] = j <= 4 ? a[c] : b[c];
    glTexImage1D(GL_TEXTURE_1D, 0, 3, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, stripe);
}

static void teapot() { glFrontFace(GL_CW); auxSolidTeapot(2.0); glFrontFace(GL_CCW); }
static void sphere() { auxSolidSphere(2.0); }
static void cube() { auxSolidCube(2.5); }
static void (*const shapes[3])() = { teapot, sphere, cube };

void CALLBACK keyP() { plane = (plane + 1) % 3; }
void CALLBACK keyE() { mode = !mode; }
void CALLBACK keyC()
{
    static const GLubyte red[3] = { 255, 0, 0 }, green[3] = { 0, 255, 0 };
    static const GLubyte white[3] = { 255, 255, 255 }, violet[3] = { 120, 0, 200 };
    palette = !palette;
    if (palette) loadStripes(white, violet);
    else loadStripes(red, green);
}
void CALLBACK keyO() { shape = (shape + 1) % 3; }
void CALLBACK keyUp() { rx -= 20; }
void CALLBACK keyDown() { rx += 20; }
void CALLBACK keyLeft() { ry -= 20; }
void CALLBACK keyRight() { ry += 20; }

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode ? GL_EYE_LINEAR : GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, mode ? GL_EYE_PLANE : GL_OBJECT_PLANE, planes[plane]);
    glRotatef(rx, 1, 0, 0);
    glRotatef(ry, 0, 1, 0);
    glRotatef(45, 0, 0, 1);
    shapes[shape]();
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double r = w <= h ? (double)h / w : (double)w / h;
    if (w <= h) glOrtho(-3.5, 3.5, -3.5 * r, 3.5 * r, -3.5, 3.5);
    else glOrtho(-3.5 * r, 3.5 * r, -3.5, 3.5, -3.5, 3.5);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    static const GLubyte red[3] = { 255, 0, 0 }, green[3] = { 0, 255, 0 };
    auxInitDisplayMode(AUX_SINGLE | AUX_RGBA | AUX_DEPTH);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("texgen");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    loadStripes(red, green);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_1D);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glMaterialf(GL_FRONT, GL_SHININESS, 64);
    auxKeyFunc(AUX_p, keyP);
    auxKeyFunc(AUX_e, keyE);
    auxKeyFunc(AUX_c, keyC);
    auxKeyFunc(AUX_o, keyO);
    auxKeyFunc(AUX_UP, keyUp);
    auxKeyFunc(AUX_DOWN, keyDown);
    auxKeyFunc(AUX_LEFT, keyLeft);
    auxKeyFunc(AUX_RIGHT, keyRight);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
