// Correct variant of lab 4 app 2 as a C++ file: void main, two quadric objects (the solids in
// GLU_LINE, the flat shapes in GLU_SILHOUETTE), one small function per shape, another order and
// layout (flat shapes on top), a black background. Must get full marks.
#include <windows.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>

GLUquadric *corp, *plan;

void la(float x, float y, void (*desen)())
{
    glPushMatrix();
    glTranslatef(x, y, 0);
    desen();
    glPopMatrix();
}

void inclina() { glRotatef(-65, 1, 0, 0); }

void sfera() { inclina(); gluSphere(corp, 32, 14, 10); }
void cilindru() { inclina(); gluCylinder(corp, 28, 28, 55, 16, 3); }
void con() { inclina(); gluCylinder(corp, 30, 0, 55, 16, 3); }
void cub() { inclina(); glRotatef(45, 0, 0, 1); gluCylinder(corp, 30, 30, 42.4, 4, 1); }
void prisma6() { inclina(); gluCylinder(corp, 30, 30, 45, 6, 1); }
void prisma3() { inclina(); gluCylinder(corp, 30, 30, 45, 3, 1); }
void piramida() { inclina(); gluCylinder(corp, 30, 0, 45, 4, 1); }
void trunchi() { inclina(); gluCylinder(corp, 30, 18, 35, 4, 1); }
void disc() { gluDisk(plan, 10, 30, 24, 2); }
void cerc() { gluDisk(plan, 29, 30, 48, 1); }
void sector_disc() { gluPartialDisk(plan, 10, 30, 16, 2, 45, 135); }
void sector_cerc() { gluPartialDisk(plan, 0, 30, 16, 1, 45, 135); }
void hexagon() { gluDisk(plan, 0, 30, 6, 1); }
void pentagon() { gluDisk(plan, 0, 30, 5, 1); }
void triunghi() { gluDisk(plan, 0, 30, 3, 1); }

void CALLBACK display()
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glColor3f(1, 1, 0.4f);
    la(-210, 110, disc);
    la(-140, 110, cerc);
    la(-70, 110, sector_disc);
    la(0, 110, sector_cerc);
    la(70, 110, hexagon);
    la(140, 110, pentagon);
    la(210, 110, triunghi);
    glColor3f(0.4f, 1, 1);
    la(-200, 0, sfera);
    la(-100, -10, cilindru);
    la(0, -10, con);
    la(100, -10, cub);
    la(200, -10, prisma6);
    la(-100, -120, prisma3);
    la(0, -120, piramida);
    la(100, -120, trunchi);
    glFlush();
}

void CALLBACK myReshape(GLsizei w, GLsizei h)
{
    if (!h) return;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double r = (double)w / h;
    if (r <= 1)
        glOrtho(-160, 160, -160 / r, 160 / r, -100, 100);
    else
        glOrtho(-160 * r, 160 * r, -160, 160, -100, 100);
    glMatrixMode(GL_MODELVIEW);
}

void main()
{
    auxInitDisplayMode(AUX_SINGLE | AUX_RGB);
    auxInitPosition(0, 0, 500, 320);
    auxInitWindow("Cvadrice");
    glClearColor(0, 0, 0, 1);
    corp = gluNewQuadric();
    gluQuadricDrawStyle(corp, GLU_LINE);
    plan = gluNewQuadric();
    gluQuadricDrawStyle(plan, GLU_SILHOUETTE);
    auxReshapeFunc(myReshape);
    auxMainLoop(display);
}
