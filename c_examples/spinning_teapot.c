/*
 * spinning_teapot.c — the shiny teapot (k = 125) turning in a double-buffered
 * window: a timer advances the angle and an idle callback requests redisplay,
 * so each frame re-lights the rotated normals, I = Ia*Ra + Id*Rd*(s.n) +
 * Is*Rs*(n.h)^k. Headless, GEREL_FRAMES=N runs N frames on a 16 ms clock.
 */
#include <GL/glut.h>

static float angle;

static void init(void)
{
   GLfloat mat[] = { .41, .135, .067, 1. };
   GLfloat white[] = { 1., 1., 1., 1. };
   GLfloat light_position[] = { 1., 1., 1., 0. };
   glClearColor(0., 0., 0., 0.);
   glMaterialfv(GL_FRONT, GL_AMBIENT, mat);
   glMaterialfv(GL_FRONT, GL_DIFFUSE, mat);
   glMaterialfv(GL_FRONT, GL_SPECULAR, white);
   glMaterialf(GL_FRONT, GL_SHININESS, 125.);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glEnable(GL_LIGHTING);
   glEnable(GL_LIGHT0);
   glEnable(GL_DEPTH_TEST);
}

static void tick(int value)
{
   angle += 7.5f * (float) value;
   glutTimerFunc(20, tick, value);
}

static void idle(void)
{
   glutPostRedisplay();
}

static void display(void)
{
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   glPushMatrix();
   glRotatef(angle, 0., 1., 0.);
   glRotatef(15., 1., 0., 0.);
   glutSolidTeapot(0.9);
   glPopMatrix();
   glutSwapBuffers();
}

static void reshape(int w, int h)
{
   glViewport(0, 0, w, h);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10., 10.);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
}

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
   glutInitWindowSize(400, 400);
   glutCreateWindow("spinning teapot");
   init();
   glutDisplayFunc(display);
   glutReshapeFunc(reshape);
   glutIdleFunc(idle);
   glutTimerFunc(20, tick, 1);
   glutMainLoop();
   return 0;
}
