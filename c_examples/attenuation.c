/*
 * attenuation.c — a point source with attenuation A = 1 / (kc + kl*d + kq*d^2),
 * kc = .2, kl = .3, kq = .1: the diffuse and specular terms fall off with the
 * distance d from the light at (0, 2, 2, 1).
 */
#include "common_reshape.h"

static void init(void)
{
   GLfloat light_position[] = { 0., 2., 2., 1. };
   GLfloat mat_specular[] = { 1., 1., 1., 1. };
   GLfloat bright[] = { 2., 2., 2., 1. };
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glLightfv(GL_LIGHT0, GL_DIFFUSE, bright);
   glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, .2);
   glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, .3);
   glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, .1);
   glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
   glMaterialf(GL_FRONT, GL_SHININESS, 40.);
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
