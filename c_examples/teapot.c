/*
 * teapot.c — the lecture's shiny teapot.
 *
 * Specular highlight: Is = Rs * Ii * (n.h)^k with k = 125 (a sharp, small
 * highlight), over ambient = diffuse = (.41, .135, .067): the copper-brown of
 * the lecture's picture.
 */
#include "common_reshape.h"

static void init(void)
{
   GLfloat mat[] = { .41, .135, .067, 1. };
   GLfloat white[] = { 1., 1., 1., 1. };
   GLfloat light_position[] = { 1.0, 1.0, 1.0, 0.0 };
   glClearColor(0.0, 0.0, 0.0, 0.0);
   glShadeModel(GL_SMOOTH);
   glMaterialfv(GL_FRONT, GL_AMBIENT, mat);
   glMaterialfv(GL_FRONT, GL_DIFFUSE, mat);
   glMaterialfv(GL_FRONT, GL_SPECULAR, white);
   glMaterialf(GL_FRONT, GL_SHININESS, 125.);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glEnable(GL_LIGHTING);
   glEnable(GL_LIGHT0);
   glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   glPushMatrix();
   glRotatef(20.0, 1.0, 0.0, 0.0);
   glutSolidTeapot(1.0);
   glPopMatrix();
   glFlush();
}

int main(int argc, char **argv) { return run(argc, argv, init, display); }
