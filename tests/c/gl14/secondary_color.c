/*
 * secondary_color.c: GL 1.4's secondary colour added under GL_COLOR_SUM —
 * per vertex in glBegin/glEnd, once for a whole primitive, from an array of
 * unsigned bytes, from a display list, after a modulated texture, flat
 * shaded, on lines and on wide and narrow points; and a lit sphere whose
 * separate specular colour is added the same way.
 */
#include <GL/glut.h>

static GLuint list;

static void init(void)
{
   static GLubyte checker[8][8][4];
   for (int i = 0; i < 8; i++)
      for (int j = 0; j < 8; j++) {
         GLubyte c = ((i + j) & 1) ? 200 : 60;
         checker[i][j][0] = c;
         checker[i][j][1] = (GLubyte)(255 - c);
         checker[i][j][2] = 128;
         checker[i][j][3] = 255;
      }
   glClearColor(0.1f, 0.1f, 0.15f, 0.0f);
   glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
   glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
   list = glGenLists(1);
   glNewList(list, GL_COMPILE);
   glBegin(GL_TRIANGLES);
   glColor3f(0.2f, 0.2f, 0.6f);
   glSecondaryColor3f(0.6f, 0.0f, 0.0f);
   glVertex2f(-0.9f, -0.9f);
   glSecondaryColor3ub(0, 200, 0);
   glVertex2f(-0.4f, -0.9f);
   glSecondaryColor3d(0.0, 0.0, 0.7);
   glVertex2f(-0.65f, -0.5f);
   glEnd();
   glEndList();
}

static void display(void)
{
   static const GLfloat strip[] = { 0.1f, -0.9f, 0.1f, -0.5f, 0.5f, -0.9f, 0.5f, -0.5f, 0.9f, -0.9f, 0.9f, -0.5f };
   static const GLubyte spec[] = { 255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0, 0, 255, 255, 128, 128, 128 };
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   /* The window's square, nearer for larger z (so the sphere's lit side). */
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
   glMatrixMode(GL_MODELVIEW);
   glEnable(GL_COLOR_SUM);

   /* Per-vertex secondary colours, primary constant. */
   glBegin(GL_TRIANGLES);
   glColor3f(0.3f, 0.3f, 0.3f);
   glSecondaryColor3f(0.7f, 0.0f, 0.0f);
   glVertex2f(-0.9f, 0.5f);
   glSecondaryColor3f(0.0f, 0.7f, 0.0f);
   glVertex2f(-0.4f, 0.5f);
   glSecondaryColor3f(0.0f, 0.0f, 0.7f);
   glVertex2f(-0.65f, 0.9f);
   glEnd();

   /* One secondary colour for the primitive, per-vertex primaries. */
   glSecondaryColor3f(0.0f, 0.25f, 0.5f);
   glBegin(GL_QUADS);
   glColor3f(1.0f, 0.0f, 0.0f);
   glVertex2f(-0.3f, 0.5f);
   glColor3f(0.0f, 1.0f, 0.0f);
   glVertex2f(0.2f, 0.5f);
   glColor3f(0.0f, 0.0f, 1.0f);
   glVertex2f(0.2f, 0.9f);
   glColor3f(1.0f, 1.0f, 1.0f);
   glVertex2f(-0.3f, 0.9f);
   glEnd();

   /* A textured quad: the sum comes after the texture environment. */
   glEnable(GL_TEXTURE_2D);
   glSecondaryColor3us(0, 0, 40000);
   glBegin(GL_QUADS);
   glColor3f(0.9f, 0.9f, 0.9f);
   glTexCoord2f(0, 0); glVertex2f(0.3f, 0.5f);
   glSecondaryColor3i(0x7fffffff, 0, 0);
   glTexCoord2f(1, 0); glVertex2f(0.9f, 0.5f);
   glSecondaryColor3b(0, 64, 0);
   glTexCoord2f(1, 1); glVertex2f(0.9f, 0.9f);
   glSecondaryColor3s(0, 0, 0);
   glTexCoord2f(0, 1); glVertex2f(0.3f, 0.9f);
   glEnd();
   glDisable(GL_TEXTURE_2D);

   /* Flat shading: the last vertex's secondary colour. */
   glShadeModel(GL_FLAT);
   glBegin(GL_TRIANGLES);
   glColor3f(0.1f, 0.1f, 0.1f);
   glSecondaryColor3f(0.9f, 0.0f, 0.0f);
   glVertex2f(-0.9f, -0.4f);
   glSecondaryColor3f(0.0f, 0.9f, 0.0f);
   glVertex2f(-0.4f, -0.4f);
   glSecondaryColor3f(0.5f, 0.5f, 0.0f);
   glVertex2f(-0.65f, 0.0f);
   glEnd();
   glShadeModel(GL_SMOOTH);

   /* Lines and points with their own secondary colours. */
   glLineWidth(3.0f);
   glBegin(GL_LINES);
   glColor3f(0.2f, 0.2f, 0.2f);
   glSecondaryColor3f(0.8f, 0.0f, 0.0f);
   glVertex2f(-0.3f, -0.4f);
   glSecondaryColor3f(0.0f, 0.0f, 0.8f);
   glVertex2f(0.2f, 0.0f);
   glEnd();
   glLineWidth(1.0f);
   glPointSize(7.0f);
   glBegin(GL_POINTS);
   glSecondaryColor3f(0.0f, 0.8f, 0.0f);
   glVertex2f(0.3f, -0.2f);
   glPointSize(1.0f);
   glEnd();
   glPointSize(2.0f);
   glBegin(GL_POINTS);
   glSecondaryColor3f(0.8f, 0.8f, 0.0f);
   glVertex2f(0.4f, -0.2f);
   glEnd();
   glPointSize(1.0f);

   /* An array of unsigned-byte secondary colours. */
   glColor3f(0.25f, 0.0f, 0.25f);
   glEnableClientState(GL_VERTEX_ARRAY);
   glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
   glVertexPointer(2, GL_FLOAT, 0, strip);
   glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, spec);
   glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
   glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
   glDisableClientState(GL_VERTEX_ARRAY);

   /* From a display list. */
   glCallList(list);

   /* Off again: nothing added. */
   glDisable(GL_COLOR_SUM);
   glSecondaryColor3f(1.0f, 1.0f, 1.0f);
   glBegin(GL_TRIANGLES);
   glColor3f(0.5f, 0.2f, 0.0f);
   glVertex2f(-0.35f, -0.9f);
   glVertex2f(0.05f, -0.9f);
   glVertex2f(-0.15f, -0.5f);
   glEnd();

   /* Lit, with a separate specular colour (added whether or not
    * GL_COLOR_SUM is on). */
   {
      GLfloat pos[] = { 1.0f, 1.0f, 1.0f, 0.0f }, white[] = { 1, 1, 1, 1 };
      glEnable(GL_LIGHTING);
      glEnable(GL_LIGHT0);
      glEnable(GL_DEPTH_TEST);
      glLightfv(GL_LIGHT0, GL_POSITION, pos);
      glMaterialfv(GL_FRONT, GL_SPECULAR, white);
      glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
      glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
      glPushMatrix();
      glTranslatef(0.7f, -0.2f, 0.0f);
      glutSolidSphere(0.22, 24, 16);
      glPopMatrix();
      glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
      glDisable(GL_DEPTH_TEST);
      glDisable(GL_LIGHTING);
   }
   glFlush();
}

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
   glutInitWindowSize(320, 320);
   glutCreateWindow(argv[0]);
   init();
   glutDisplayFunc(display);
   glutMainLoop();
   return 0;
}
