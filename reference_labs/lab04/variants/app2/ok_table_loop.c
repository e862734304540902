/* Correct variant of lab 4 app 2, written differently from the reference: every shape is a row
 * of a table (kind, position, radii, height, slices, angles) drawn in one loop, each inside its
 * own glPushMatrix/glTranslatef/glPopMatrix; GLU_FILL in colours, other sizes, a hexagonal
 * pyramid frustum, the disc as gluDisk(0, r), the circle as a thin ring, a 4x4 layout.
 * Must get full marks. */
#include "glos.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

enum { SFERA, CILINDRU, DISC, SECTOR };

struct obiect {
    int tip;
    float x, y;
    float r1, r2, h;
    int slices;
    float start, unghi;
    int inclinat;
};

static struct obiect scena[] = {
    {SFERA,    -210,  120, 30,  0,  0, 20,   0,   0, 0}, /* sfera */
    {CILINDRU,  -70,   100, 28, 28, 50, 24,   0,   0, 1}, /* cilindru */
    {CILINDRU,   70,   100, 28,  0, 55, 24,   0,   0, 1}, /* con */
    {DISC,  210,  120,  0, 32,  0, 30,   0,   0, 0}, /* disc */
    {DISC, -210,   40, 29, 32,  0, 40,   0,   0, 0}, /* cerc */
    {SECTOR,  -70,    40,  0, 32,  0, 30,  30,  90, 0}, /* sector de disc */
    {SECTOR,   70,    40, 29, 32,  0, 30,  30,  90, 0}, /* sector de cerc */
    {CILINDRU,  210,   15, 28, 28, 40,  4,   0,   0, 1}, /* cub */
    {CILINDRU, -210,  -60, 28, 28, 40,  6,   0,   0, 1}, /* prisma hexagonala */
    {CILINDRU,  -70,   -60, 28, 28, 40,  3,   0,   0, 1}, /* prisma triunghiulara */
    {CILINDRU,   70,   -60, 28,  0, 40,  4,   0,   0, 1}, /* piramida */
    {CILINDRU,  210,  -60, 28, 14, 35,  6,   0,   0, 1}, /* trunchi de piramida */
    {DISC, -210, -130,  0, 30,  0,  6,   0,   0, 0}, /* hexagon */
    {DISC,  -70,  -130,  0, 30,  0,  5,   0,   0, 0}, /* pentagon */
    {DISC,   70,  -130,  0, 30,  0,  3,   0,   0, 0}, /* triunghi */
};

GLUquadricObj *q;

void CALLBACK display(void)
{
    int i, n = sizeof(scena) / sizeof(scena[0]);
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    for (i = 0; i < n; i++) {
        struct obiect *o = &scena[i];
        glColor3f((i % 3) * 0.4f, ((i + 1) % 3) * 0.35f, ((i + 2) % 3) * 0.45f);
        glPushMatrix();
        glTranslatef(o->x, o->y, 0.0);
        if (o->inclinat) glRotatef(-70.0, 1.0, 0.0, 0.0);
        switch (o->tip) {
        case SFERA: gluSphere(q, o->r1, o->slices, 12); break;
        case CILINDRU: gluCylinder(q, o->r1, o->r2, o->h, o->slices, 1); break;
        case DISC: gluDisk(q, o->r1, o->r2, o->slices, 1); break;
        case SECTOR: gluPartialDisk(q, o->r1, o->r2, o->slices, 1, o->start, o->unghi); break;
        }
        glPopMatrix();
    }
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
                160.0 * (GLfloat)h / (GLfloat)w, -200.0, 200.0);
    else
        glOrtho(-160.0 * (GLfloat)w / (GLfloat)h,
                160.0 * (GLfloat)w / (GLfloat)h, -160.0, 160.0, -200.0, 200.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv)
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 600, 400);
    auxInitWindow("Cvadrice");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_FILL);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
    return 0;
}
