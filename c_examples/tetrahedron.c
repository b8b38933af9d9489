/*
 * tetrahedron.c — the lecture's tetrahedron: four GL_TRIANGLES with one
 * glNormal3f per face (not unit length, so GL_NORMALIZE makes them so), flat
 * shaded: each face gets one colour, Id = Rd * Ii * (s.n) with its own n.
 */
#include "common_reshape.h"

static void triangle(float v[][3], int a, int b, int c)
{
   glBegin(GL_TRIANGLES);
   glVertex3fv(v[a]);
   glVertex3fv(v[b]);
   glVertex3fv(v[c]);
   glEnd();
}

static void tetrahedron(void)
{
   float v[][3] = { { -1., -1., -1. }, { 1., -1., 1. }, { -1., 1., 1. }, { 1., 1., -1. } };
   glNormal3f(-1., -1., 1.);
   triangle(v, 0, 1, 2);
   glNormal3f(1., 1., 1.);
   triangle(v, 1, 3, 2);
   glNormal3f(-1., 1., -1.);
   triangle(v, 0, 2, 3);
   glNormal3f(1., -1., -1.);
   triangle(v, 0, 3, 1);
}

static void init(void)
{
   GLfloat light_position[] = { 1.0, 2.0, 3.0, 0.0 };
   glClearColor(0.0, 0.0, 0.0, 0.0);
   glShadeModel(GL_FLAT);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glEnable(GL_NORMALIZE);
   glEnable(GL_LIGHTING);
   glEnable(GL_LIGHT0);
   glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   glPushMatrix();
   glRotatef(30.0, 1.0, 1.0, 0.0);
   glScalef(0.8, 0.8, 0.8);
   tetrahedron();
   glPopMatrix();
   glFlush();
}

int main(int argc, char **argv) { return run(argc, argv, init, display); }
