/*
 * spot_light.c — a spot light: the point source's intensity is multiplied by
 * (max(-s.d, 0))^e inside the cone of half-angle 20 degrees around the spot
 * direction d, and is zero outside it (e = 10).
 */
#include "common_reshape.h"

static void init(void)
{
   GLfloat light_position[] = { 0., 0., 3., 1. };
   GLfloat spot_direction[] = { .1, .2, -1. };
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_direction);
   glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 20.);
   glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10.);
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
