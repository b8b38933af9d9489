/*
 * flat_vs_smooth.c — flat versus smooth (Gouraud) shading of the same lit
 * sphere: GL_FLAT gives each triangle the colour its last vertex computes,
 * GL_SMOOTH interpolates the per-vertex colours I(v) across each triangle.
 */
#include <GL/glut.h>

static void init(void)
{
   GLfloat light_position[] = { 1., 1., 1., 0. };
   GLfloat mat_specular[] = { 1., 1., 1., 1. };
   glClearColor(0.0, 0.0, 0.0, 0.0);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
   glMaterialf(GL_FRONT, GL_SHININESS, 50.);
   glEnable(GL_LIGHTING);
   glEnable(GL_LIGHT0);
   glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   glShadeModel(GL_FLAT);
   glPushMatrix();
   glTranslatef(-1.1, 0., 0.);
   glutSolidSphere(1.0, 16, 12);
   glPopMatrix();
   glShadeModel(GL_SMOOTH);
   glPushMatrix();
   glTranslatef(1.1, 0., 0.);
   glutSolidSphere(1.0, 16, 12);
   glPopMatrix();
   glFlush();
}

static void reshape(int w, int h)
{
   glViewport(0, 0, (GLsizei) w, (GLsizei) h);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glOrtho(-2.5, 2.5, -2.5*(GLfloat)h/(GLfloat)w, 2.5*(GLfloat)h/(GLfloat)w, -10.0, 10.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
}

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
   glutInitWindowSize(600, 300);
   glutCreateWindow(argv[0]);
   init();
   glutDisplayFunc(display);
   glutReshapeFunc(reshape);
   glutMainLoop();
   return 0;
}
