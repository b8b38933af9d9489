/*
 * fog_coord.c: GL 1.4's fog coordinates — GL_FOG_COORDINATE_SOURCE set to
 * GL_FOG_COORDINATE, coordinates per vertex (negative ones too: the absolute
 * value is used) and from an array, under linear and exp2 fog; then back to
 * the fragment depth in the same frame.
 *
 * Not drawn here: a pixel rectangle under fog. GL fogs its fragments with the
 * raster position's distance (the current fog coordinate under
 * GL_FOG_COORDINATE), which gerel does; Mesa's gallium drivers draw pixel
 * rectangles with a vertex shader that writes no fog coordinate, so theirs
 * are fogged as if at distance 0 (see src/context/pixels.rs).
 */
#include <GL/glut.h>

static void display(void)
{
   static const GLfloat verts[] = { -0.9f, -0.9f, -0.9f, -0.3f, 0.0f, -0.9f, 0.0f, -0.3f, 0.9f, -0.9f, 0.9f, -0.3f };
   static const GLfloat coords[] = { 0.0f, 2.0f, 4.0f, 6.0f, 8.0f, 10.0f };
   GLfloat fog_color[] = { 0.6f, 0.7f, 0.8f, 1.0f };

   glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
   glClear(GL_COLOR_BUFFER_BIT);
   glEnable(GL_FOG);
   glFogfv(GL_FOG_COLOR, fog_color);
   glFogi(GL_FOG_MODE, GL_LINEAR);
   glFogf(GL_FOG_START, 0.0f);
   glFogf(GL_FOG_END, 10.0f);
   glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);

   /* Per vertex, through glFogCoordf, glFogCoordd and the vector forms. */
   glBegin(GL_TRIANGLES);
   glColor3f(1.0f, 0.0f, 0.0f);
   glFogCoordf(0.0f);
   glVertex2f(-0.9f, 0.1f);
   glFogCoordd(-9.0);
   glVertex2f(-0.1f, 0.1f);
   {
      GLfloat f = 4.5f;
      glFogCoordfv(&f);
   }
   glVertex2f(-0.5f, 0.9f);
   glEnd();

   /* One coordinate for the whole quad, beyond the end (all fog). */
   glFogCoordf(12.0f);
   glBegin(GL_QUADS);
   glColor3f(0.0f, 1.0f, 0.0f);
   glVertex2f(0.1f, 0.1f);
   glVertex2f(0.4f, 0.1f);
   glVertex2f(0.4f, 0.4f);
   glVertex2f(0.1f, 0.4f);
   glEnd();

   /* From an array, under exp2 fog. */
   glFogi(GL_FOG_MODE, GL_EXP2);
   glFogf(GL_FOG_DENSITY, 0.25f);
   glColor3f(0.0f, 0.3f, 1.0f);
   glEnableClientState(GL_VERTEX_ARRAY);
   glEnableClientState(GL_FOG_COORDINATE_ARRAY);
   glVertexPointer(2, GL_FLOAT, 0, verts);
   glFogCoordPointer(GL_FLOAT, 0, coords);
   glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
   glDisableClientState(GL_FOG_COORDINATE_ARRAY);
   glDisableClientState(GL_VERTEX_ARRAY);

   /* Back to the fragment depth: a quad at eye depth 0 is unfogged. */
   glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
   glBegin(GL_QUADS);
   glColor3f(1.0f, 1.0f, 0.0f);
   glVertex2f(0.1f, 0.5f);
   glVertex2f(0.4f, 0.5f);
   glVertex2f(0.4f, 0.8f);
   glVertex2f(0.1f, 0.8f);
   glEnd();
   glDisable(GL_FOG);
   glFlush();
}

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
   glutInitWindowSize(300, 300);
   glutCreateWindow(argv[0]);
   glutDisplayFunc(display);
   glutMainLoop();
   return 0;
}
