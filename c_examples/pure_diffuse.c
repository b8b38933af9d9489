/*
 * pure_diffuse.c — diffuse reflection only (Lambert's cosine law):
 * Id = Rd * Ii * max(s.n, 0) from a directional source at (1, 1, 1, 0); no
 * ambient, no specular, so the unlit half is black.
 */
#include "common_reshape.h"

static void init(void)
{
   GLfloat no_ambient[] = { 0., 0., 0., 1. };
   GLfloat mat_diffuse[] = { .8, .6, .2, 1. };
   GLfloat light_position[] = { 1., 1., 1., 0. };
   glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_ambient);
   glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glEnable(GL_LIGHT0);
   glClearColor(0.0, 0.0, 0.0, 0.0);
   glShadeModel(GL_SMOOTH);
   glEnable(GL_LIGHTING);
   glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   glutSolidSphere(1.0, 40, 32);
   glFlush();
}

int main(int argc, char **argv) { return run(argc, argv, init, display); }
