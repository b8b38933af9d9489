/*
 * quadrics.c — GLU's quadrics under the lecture's lighting, in every draw
 * style: filled spheres, cylinders and disks (smooth and flat normals, outside
 * and inside), lines, silhouettes and points. Lit by
 * I = Ia*Ra + Id*Rd*max(s.n, 0) + Is*Rs*max(n.h, 0)^k per vertex.
 */
#include <GL/glut.h>

static GLUquadric *q;

static void init(void)
{
   GLfloat light_position[] = { 1., 2., 3., 0. };
   GLfloat mat_specular[] = { .8, .8, .8, 1. };
   glClearColor(0., 0., 0., 1.);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_specular);
   glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.);
   glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
   glEnable(GL_LIGHTING);
   glEnable(GL_LIGHT0);
   glEnable(GL_DEPTH_TEST);
   q = gluNewQuadric();
}

static void at(int i)
{
   glLoadIdentity();
   gluLookAt(0., 0., 12., 0., 0., 0., 0., 1., 0.);
   glTranslatef(-3.3f + 2.2f * (i % 4), 2.2f - 2.2f * (i / 4), 0.);
   glRotatef(-50.f + 7.f * i, 1.f, 0.4f, 0.f);
}

static void display(void)
{
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   gluQuadricDrawStyle(q, GLU_FILL);
   gluQuadricNormals(q, GLU_SMOOTH);
   at(0); gluSphere(q, 0.9, 18, 12);
   at(1); gluCylinder(q, 0.8, 0.4, 1.4, 16, 3);
   at(2); gluDisk(q, 0.3, 0.9, 20, 3);
   at(3); gluPartialDisk(q, 0.0, 0.9, 16, 4, 30., 250.);
   gluQuadricNormals(q, GLU_FLAT);
   at(4); gluSphere(q, 0.9, 12, 8);
   at(5); gluCylinder(q, 0.7, 0.7, 1.2, 10, 2);
   gluQuadricOrientation(q, GLU_INSIDE);
   at(6); gluSphere(q, 0.9, 14, 10);
   gluQuadricOrientation(q, GLU_OUTSIDE);
   gluQuadricNormals(q, GLU_SMOOTH);
   gluQuadricTexture(q, GL_TRUE);
   at(7); gluSphere(q, 0.9, 16, 12);
   gluQuadricTexture(q, GL_FALSE);
   gluQuadricDrawStyle(q, GLU_LINE);
   at(8); gluSphere(q, 0.9, 12, 8);
   at(9); gluPartialDisk(q, 0.2, 0.9, 12, 3, 0., 270.);
   gluQuadricDrawStyle(q, GLU_SILHOUETTE);
   at(10); gluCylinder(q, 0.8, 0.5, 1.2, 12, 3);
   gluQuadricDrawStyle(q, GLU_POINT);
   glPointSize(2.);
   at(11); gluSphere(q, 0.9, 12, 8);
   glFlush();
}

static void reshape(int w, int h)
{
   glViewport(0, 0, w, h);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   gluPerspective(40.0, (double) w / (double) h, 1.0, 30.0);
   glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
   glutInitWindowSize(640, 480);
   glutCreateWindow("GLU quadrics");
   init();
   glutDisplayFunc(display);
   glutReshapeFunc(reshape);
   glutMainLoop();
   gluDeleteQuadric(q);
   return 0;
}
