/*
 * cylinder.c — the lecture's cylinder: one GL_QUAD_STRIP whose normals are
 * (cos t, 0, sin t), so Lambert's law Id = Rd * Ii * (s.n) shades it from
 * bright to dark around its side (Gouraud-interpolated between the strips).
 */
#include <math.h>
#include "common_reshape.h"

static void init(void)
{
   GLfloat light_position[] = { 1.0, 1.0, 1.0, 0.0 };
   glClearColor(0.0, 0.0, 0.0, 0.0);
   glShadeModel(GL_SMOOTH);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glEnable(GL_LIGHTING);
   glEnable(GL_LIGHT0);
   glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
   int j, nslice = 24;
   double t, dt;
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   glPushMatrix();
   glRotatef(20.0, 1.0, 0.0, 0.0);
   glTranslatef(0.0, -1.0, 0.0);
   /* Draw a cylinder */
   glBegin(GL_QUAD_STRIP);
   t = 0.;
   dt = (360. / nslice) * 3.1416 / 180.;
   for (j = 0; j <= nslice; ++j) {
      glNormal3f(cos(t), 0., sin(t));
      glVertex3f(cos(t), 0., sin(t));
      glVertex3f(cos(t), 2., sin(t));
      t = t + dt;
   }
   glEnd();
   glPopMatrix();
   glFlush();
}

int main(int argc, char **argv) { return run(argc, argv, init, display); }
