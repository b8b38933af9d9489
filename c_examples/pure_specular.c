/*
 * pure_specular.c — specular reflection only: Is = Rs * Ii * (n.h)^k with
 * k = 50 and h = normalize(s + v); diffuse and ambient are zero, so only the
 * highlight shows.
 */
#include "common_reshape.h"

static void init(void)
{
   GLfloat no_ambient[] = { 0., 0., 0., 1. };
   GLfloat black[] = { 0., 0., 0., 1. };
   GLfloat white[] = { 1., 1., 1., 1. };
   GLfloat light_position[] = { 1., 1., 1., 0. };
   glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_ambient);
   glMaterialfv(GL_FRONT, GL_AMBIENT, black);
   glMaterialfv(GL_FRONT, GL_DIFFUSE, black);
   glMaterialfv(GL_FRONT, GL_SPECULAR, white);
   glMaterialf(GL_FRONT, GL_SHININESS, 50.);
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
