/*
 * shapes.c — freeglut's solids under one directional light, in a
 * double-buffered window: sphere, cube, cone, torus, cylinder, the platonic
 * solids and the rhombic dodecahedron, each lit by I = Ia*Ra + Id*Rd*(s.n) +
 * Is*Rs*(n.h)^k, plus GLU's quadrics (gluSphere, gluCylinder, gluDisk).
 */
#include <GL/freeglut.h>  /* glutSolidCylinder, glutSolidRhombicDodecahedron */

static void init(void)
{
   GLfloat light_position[] = { 1., 2., 3., 0. };
   GLfloat mat_specular[] = { .6, .6, .6, 1. };
   glClearColor(0.1, 0.1, 0.15, 1.0);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
   glMaterialf(GL_FRONT, GL_SHININESS, 30.);
   glEnable(GL_LIGHTING);
   glEnable(GL_LIGHT0);
   glEnable(GL_DEPTH_TEST);
   glEnable(GL_NORMALIZE);
}

static void at(int i, float s)
{
   glLoadIdentity();
   gluLookAt(0., 0., 11., 0., 0., 0., 0., 1., 0.);
   glTranslatef(-3.3f + 2.2f * (i % 4), 2.2f - 2.2f * (i / 4), 0.);
   glRotatef(30.f + 10.f * i, 1.f, 1.f, 0.f);
   glScalef(s, s, s);
}

static void display(void)
{
   GLUquadric *q = gluNewQuadric();
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   at(0, 0.8f); glutSolidSphere(1.0, 24, 18);
   at(1, 1.0f); glutSolidCube(1.2);
   at(2, 0.8f); glutSolidCone(0.8, 1.5, 20, 6);
   at(3, 0.6f); glutSolidTorus(0.4, 1.0, 16, 24);
   at(4, 0.7f); glutSolidCylinder(0.7, 1.4, 20, 4);
   at(5, 0.8f); glutSolidTetrahedron();
   at(6, 0.8f); glutSolidOctahedron();
   at(7, 0.45f); glutSolidDodecahedron();
   at(8, 0.8f); glutSolidIcosahedron();
   at(9, 0.8f); glutSolidRhombicDodecahedron();
   at(10, 0.8f); gluSphere(q, 1.0, 20, 14);
   at(11, 0.7f); gluCylinder(q, 0.8, 0.3, 1.5, 18, 5);
   gluDeleteQuadric(q);
   glutSwapBuffers();
}

static void reshape(int w, int h)
{
   glViewport(0, 0, w, h);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   gluPerspective(45.0, (double) w / (double) h, 1.0, 20.0);
   glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
   glutInitWindowSize(640, 480);
   glutCreateWindow("freeglut shapes");
   init();
   glutDisplayFunc(display);
   glutReshapeFunc(reshape);
   glutMainLoop();
   return 0;
}
