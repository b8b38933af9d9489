/*
 * local_viewer.c — the true viewing angle: with GL_LIGHT_MODEL_LOCAL_VIEWER
 * the view vector v runs from each point to the eye, so h = normalize(s + v)
 * varies over the surface and the highlight shifts (v = (0,0,1) otherwise).
 */
#include "common_reshape.h"

static void init(void)
{
   GLfloat light_position[] = { 1., 1., 1., 0. };
   GLfloat mat_specular[] = { 1., 1., 1., 1. };
   glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
   glMaterialf(GL_FRONT, GL_SHININESS, 50.);
   glEnable(GL_LIGHT0);
   glMatrixMode(GL_MODELVIEW);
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
