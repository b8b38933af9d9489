/*
 * point_parameters.c: GL 1.4's point parameters — points whose size falls
 * with their distance (GL_POINT_DISTANCE_ATTENUATION), bounded by
 * GL_POINT_SIZE_MIN and GL_POINT_SIZE_MAX, drawn one by one, from arrays
 * with glMultiDrawArrays and glMultiDrawElements, and as the corners of a
 * polygon in GL_POINT mode; then unattenuated points clamped by the maximum.
 */
#include <GL/glut.h>

static void display(void)
{
   static GLfloat row[10][3];
   static const GLint firsts[] = { 0, 6 };
   static const GLsizei counts[] = { 4, 3 };
   static const GLushort idx_a[] = { 9, 7, 5 };
   static const GLubyte idx_b[] = { 0, 2 };
   const GLvoid *indices[] = { idx_a, idx_b };
   static const GLsizei index_counts[] = { 3, 2 };
   GLfloat quadratic[] = { 0.0f, 0.0f, 0.02f };
   GLfloat linear[] = { 0.5f, 0.1f, 0.0f };
   for (int i = 0; i < 10; i++) {
      row[i][0] = -2.0f + 0.45f * (GLfloat)i;
      row[i][1] = 0.0f;
      row[i][2] = -2.0f - 1.5f * (GLfloat)i;
   }

   glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
   glClear(GL_COLOR_BUFFER_BIT);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 40.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();

   /* One by one, quadratic attenuation, bounded below by 2 and above by 30. */
   glPointSize(40.0f);
   glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
   glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
   glPointParameteri(GL_POINT_SIZE_MAX, 30);
   glBegin(GL_POINTS);
   for (int i = 0; i < 10; i++) {
      glColor3f(1.0f, 0.1f * (GLfloat)i, 0.0f);
      glVertex3f(row[i][0], 0.9f + 0.05f * (GLfloat)i, row[i][2]);
   }
   glEnd();

   /* From arrays, linear attenuation. */
   glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, linear);
   glPointSize(12.0f);
   glColor3f(0.2f, 1.0f, 0.4f);
   glEnableClientState(GL_VERTEX_ARRAY);
   glVertexPointer(3, GL_FLOAT, 0, row);
   glMultiDrawArrays(GL_POINTS, firsts, counts, 2);
   glTranslatef(0.0f, -0.8f, 0.0f);
   glColor3f(0.3f, 0.5f, 1.0f);
   glMultiDrawElements(GL_POINTS, index_counts, GL_UNSIGNED_SHORT, indices, 1);
   glMultiDrawElements(GL_POINTS, index_counts + 1, GL_UNSIGNED_BYTE, indices + 1, 1);
   glDisableClientState(GL_VERTEX_ARRAY);

   /* A polygon's corners as attenuated points. */
   glLoadIdentity();
   glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
   glColor3f(1.0f, 1.0f, 1.0f);
   glBegin(GL_QUADS);
   glVertex3f(-1.5f, -1.5f, -3.0f);
   glVertex3f(-0.5f, -1.5f, -5.0f);
   glVertex3f(-0.5f, -0.5f, -9.0f);
   glVertex3f(-1.5f, -0.5f, -14.0f);
   glEnd();
   glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

   /* Not attenuated: every point 9 pixels, clamped by the maximum. */
   glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0f);
   glPointParameterf(GL_POINT_SIZE_MAX, 9.0f);
   glPointSize(20.0f);
   glBegin(GL_POINTS);
   glColor3f(1.0f, 0.0f, 1.0f);
   glVertex3f(0.8f, -1.2f, -3.0f);
   glVertex3f(1.5f, -2.0f, -9.0f);
   glEnd();
   glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);
   glPointSize(1.0f);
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
