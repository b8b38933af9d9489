/*
 * pale_red_yellow_light.c — the lecture's second light colouring: a very
 * pale red ambient (.1, 0, 0) with yellow diffuse and specular (1, 1, 0); each
 * of R, G, B is lit separately, so the sphere turns yellow with no blue.
 */
#include "common_reshape.h"

static void init(void)
{
   GLfloat a[] = { 0.1, 0., 0., 1. };  /* Very pale red */
   GLfloat d[] = { 1., 1., 0., 1. };   /* Yellow */
   GLfloat s[] = { 1., 1., 0., 1. };   /* Yellow */
   GLfloat light_position[] = { 1., 1., 1., 0. };
   GLfloat mat_specular[] = { 1., 1., 1., 1. };
   glLightfv(GL_LIGHT0, GL_AMBIENT, a);
   glLightfv(GL_LIGHT0, GL_DIFFUSE, d);
   glLightfv(GL_LIGHT0, GL_SPECULAR, s);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
   glMaterialf(GL_FRONT, GL_SHININESS, 50.);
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
