/*
 * pure_ambient.c — ambient reflection only: Ia = Ra * I_Am, the same at every
 * point, no direction; the global ambient light is (.9, .9, .9) and the light
 * source is off, so the sphere is a flat disc of colour Ra * .9.
 */
#include "common_reshape.h"

static void init(void)
{
   GLfloat global_ambient[] = { .9, .9, .9, 1. };
   GLfloat mat_ambient[] = { .3, .5, .8, 1. };
   glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
   glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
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
