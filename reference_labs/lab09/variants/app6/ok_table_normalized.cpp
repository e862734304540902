// Correct variant of lab 9 app 6 as a C++ file: void main, <GL\glaux.h>, the cube from a vertex
// table and a face index table, each vertex normal computed as the average of the normals of the
// three faces that meet there and then normalised (no GL_NORMALIZE), culling of the back faces
// instead of the depth test, a directional source turned by the arrows (15 degrees a press).
// Must get full marks.
#include <windows.h>
#include <math.h>
#include <GL\gl.h>
#include <GL\glu.h>
#include <GL\glaux.h>

static const float V[8][3] = { { -0.5f, -0.5f, -0.5f }, { 0.5f, -0.5f, -0.5f },
                               { 0.5f, 0.5f, -0.5f },   { -0.5f, 0.5f, -0.5f },
                               { -0.5f, -0.5f, 0.5f },  { 0.5f, -0.5f, 0.5f },
                               { 0.5f, 0.5f, 0.5f },    { -0.5f, 0.5f, 0.5f } };
// counter-clockwise seen from outside
static const int F[6][4] = { { 4, 5, 6, 7 }, { 1, 0, 3, 2 }, { 5, 1, 2, 6 },
                             { 0, 4, 7, 3 }, { 7, 6, 2, 3 }, { 0, 1, 5, 4 } };
static const float FN[6][3] = { { 0, 0, 1 }, { 0, 0, -1 }, { 1, 0, 0 },
                                { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 } };
static float N[8][3];
static float azimut = 0, elevatie = 0;

void CALLBACK left() { azimut -= 15; }
void CALLBACK right() { azimut += 15; }
void CALLBACK up() { elevatie += 15; }
void CALLBACK down() { elevatie -= 15; }

static void computeNormals()
{
    for (int v = 0; v < 8; v++) {
        float s[3] = { 0, 0, 0 };
        int n = 0;
        for (int f = 0; f < 6; f++)
            for (int k = 0; k < 4; k++)
                if (F[f][k] == v) {
                    for (int i = 0; i < 3; i++) s[i] += FN[f][i];
                    n++;
                }
        float len = sqrtf(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        for (int i = 0; i < 3; i++) N[v][i] = s[i] / n / (len / n);
    }
}

void CALLBACK display()
{
    GLfloat dir[] = { 0.3f, 0.4f, 1.0f, 0.0f };
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glPushMatrix();
    glRotatef(azimut, 0, 1, 0);
    glRotatef(elevatie, 1, 0, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glPopMatrix();
    glRotatef(30, 1, 0, 0);
    glRotatef(-40, 0, 1, 0);
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++)
        for (int k = 0; k < 4; k++) {
            glNormal3fv(N[F[f][k]]);
            glVertex3fv(V[F[f][k]]);
        }
    glEnd();
    glFlush();
}

void CALLBACK reshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-1, 1, -1.0 * h / w, 1.0 * h / w, -10, 10);
    else
        glOrtho(-1.0 * w / h, 1.0 * w / h, -1, 1, -10, 10);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    GLfloat diffuse[] = { 0.2f, 0.6f, 0.9f, 1 };
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 300, 300);
    auxInitWindow("Cub cu normale medii");
    computeNormals();
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    auxKeyFunc(AUX_LEFT, left);
    auxKeyFunc(AUX_RIGHT, right);
    auxKeyFunc(AUX_UP, up);
    auxKeyFunc(AUX_DOWN, down);
    auxReshapeFunc(reshape);
    auxMainLoop(display);
}
