/*
 * point_light.c — a point source at (2, 4, 6, 1): s = normalize(light - p)
 * changes over the surface (unlike a directional light), so both the diffuse
 * term Rd*Ii*(s.n) and the highlight (n.h)^k move with the point.
 */
#include "common_reshape.h"

static void init(void)
{
   GLfloat light_position[] = { 2., 4., 6., 1. };
   GLfloat mat_specular[] = { 1., 1., 1., 1. };
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
   glMaterialf(GL_FRONT, GL_SHININESS, 30.);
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
