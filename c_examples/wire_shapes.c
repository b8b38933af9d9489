/*
 * wire_shapes.c — freeglut's wireframe solids: the edges the lighting
 * equation I = Ia*Ra + Id*Rd*max(s.n, 0) + Is*Rs*max(n.h, 0)^k is evaluated
 * at, drawn as lines (width 1 and 2) so the tessellation Gouraud shading
 * interpolates across is visible.
 */
#include <GL/freeglut.h>

static void init(void)
{
   GLfloat light_position[] = { 1., 2., 3., 0. };
   glClearColor(0., 0., 0., 1.);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glEnable(GL_LIGHTING);
   glEnable(GL_LIGHT0);
}

static void at(int i)
{
   glLoadIdentity();
   glTranslatef(-3.3f + 2.2f * (i % 4), 2.2f - 2.2f * (i / 4), -11.f);
   glRotatef(25.f + 9.f * i, 1.f, 1.f, 0.f);
   glLineWidth(i % 3 == 0 ? 2.f : 1.f);
}

static void display(void)
{
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   at(0); glutWireSphere(0.9, 12, 8);
   at(1); glutWireCube(1.2);
   at(2); glutWireCone(0.7, 1.4, 10, 4);
   at(3); glutWireTorus(0.3, 0.7, 8, 12);
   at(4); glutWireCylinder(0.6, 1.2, 10, 3);
   at(5); glutWireTetrahedron();
   at(6); glutWireOctahedron();
   at(7); glScalef(.45f, .45f, .45f); glutWireDodecahedron();
   at(8); glutWireIcosahedron();
   at(9); glutWireRhombicDodecahedron();
   at(10); glutWireTeapot(0.7);
   at(11); glPointSize(3.f); glBegin(GL_POINTS); glVertex3f(0.f, 0.f, 0.f); glEnd();
   glFlush();
}

static void reshape(int w, int h)
{
   glViewport(0, 0, w, h);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glFrustum(-0.6 * w / h, 0.6 * w / h, -0.6, 0.6, 1.5, 30.);
   glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
   glutInitWindowSize(640, 480);
   glutCreateWindow("wire shapes");
   init();
   glutDisplayFunc(display);
   glutReshapeFunc(reshape);
   glutMainLoop();
   return 0;
}
