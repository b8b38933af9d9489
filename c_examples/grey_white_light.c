/*
 * grey_white_light.c — the lecture's first light colouring: a grey ambient
 * (.1, .1, .1) with white diffuse and specular, I = Ria*Ra + Iid*Rd*(s.n) +
 * Iis*Rs*(n.h)^k.
 */
#include "common_reshape.h"

static void init(void)
{
   GLfloat ambient0[] = { 0.1, 0.1, 0.1, 1. };  /* Grey */
   GLfloat diffuse0[] = { 1., 1., 1., 1. };     /* White */
   GLfloat specular0[] = { 1., 1., 1., 1. };    /* White */
   GLfloat light_position[] = { 1., 1., 1., 0. };
   GLfloat mat_specular[] = { 1., 1., 1., 1. };
   glLightfv(GL_LIGHT0, GL_AMBIENT, ambient0);
   glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse0);
   glLightfv(GL_LIGHT0, GL_SPECULAR, specular0);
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
