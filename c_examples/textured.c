/*
 * textured.c — texture mapping under the lecture's light: a checkered floor
 * seen in perspective (mipmapped, so distant checks do not shimmer) and a lit
 * teapot whose surface colour comes from a texture (GL_MODULATE: the lit colour
 * times the texel). The teapot's 48x40 image is not a power of two:
 * gluBuild2DMipmaps scales it to 64x32 and builds its mipmaps, sampled
 * trilinearly.
 */
#include <GL/glut.h>

#define CHECK_W 48
#define CHECK_H 40
#define FLOOR 64

static GLubyte check[CHECK_H][CHECK_W][3];
static GLuint textures[2];

/* A 48x40 image of 8x8 checks in two colours. */
static void make_checks(void)
{
   int i, j;
   for (i = 0; i < CHECK_H; i++)
      for (j = 0; j < CHECK_W; j++) {
         int on = ((i / 8) + (j / 8)) % 2;
         check[i][j][0] = on ? 240 : 30;
         check[i][j][1] = on ? 200 : 90;
         check[i][j][2] = on ? 60 : 160;
      }
}

/* The floor's mipmap chain, each level a 2x2 box filter of the one above. */
static void load_floor_levels(void)
{
   static GLubyte level[FLOOR * FLOOR * 4], next[FLOOR * FLOOR * 4];
   int size = FLOOR, l = 0, x, y, k;
   for (y = 0; y < FLOOR; y++)
      for (x = 0; x < FLOOR; x++) {
         int on = ((x / 4) + (y / 4)) % 2;
         for (k = 0; k < 3; k++)
            level[(y * FLOOR + x) * 4 + k] = on ? 255 : 40 + 40 * k;
         level[(y * FLOOR + x) * 4 + 3] = 255;
      }
   for (;;) {
      glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, level);
      if (size == 1)
         break;
      for (y = 0; y < size / 2; y++)
         for (x = 0; x < size / 2; x++)
            for (k = 0; k < 4; k++) {
               int s = level[((2 * y) * size + 2 * x) * 4 + k] + level[((2 * y) * size + 2 * x + 1) * 4 + k]
                     + level[((2 * y + 1) * size + 2 * x) * 4 + k] + level[((2 * y + 1) * size + 2 * x + 1) * 4 + k];
               next[(y * (size / 2) + x) * 4 + k] = (GLubyte) ((s + 2) / 4);
            }
      size /= 2;
      l++;
      for (k = 0; k < size * size * 4; k++)
         level[k] = next[k];
   }
}

static void init(void)
{
   GLfloat white[] = { 1., 1., 1., 1. };
   GLfloat light_position[] = { 1.0, 1.0, 1.0, 0.0 };
   glClearColor(0.1, 0.1, 0.2, 0.0);
   glShadeModel(GL_SMOOTH);
   glEnable(GL_DEPTH_TEST);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glMaterialfv(GL_FRONT, GL_SPECULAR, white);
   glMaterialf(GL_FRONT, GL_SHININESS, 50.);
   glEnable(GL_LIGHT0);

   make_checks();
   glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
   glGenTextures(2, textures);

   glBindTexture(GL_TEXTURE_2D, textures[0]);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
   gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, CHECK_W, CHECK_H, GL_RGB, GL_UNSIGNED_BYTE, check);

   glBindTexture(GL_TEXTURE_2D, textures[1]);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
   load_floor_levels();
   glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

static void display(void)
{
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   glEnable(GL_TEXTURE_2D);

   /* The floor: unlit, replaced by the texture, repeating 12 times. */
   glDisable(GL_LIGHTING);
   glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
   glBindTexture(GL_TEXTURE_2D, textures[1]);
   glBegin(GL_QUADS);
   glTexCoord2f(0.0, 0.0);
   glVertex3f(-6.0, -1.0, 4.0);
   glTexCoord2f(12.0, 0.0);
   glVertex3f(6.0, -1.0, 4.0);
   glTexCoord2f(12.0, 12.0);
   glVertex3f(6.0, -1.0, -20.0);
   glTexCoord2f(0.0, 12.0);
   glVertex3f(-6.0, -1.0, -20.0);
   glEnd();

   /* The teapot: lit white, modulated by the checks. */
   glEnable(GL_LIGHTING);
   glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
   glBindTexture(GL_TEXTURE_2D, textures[0]);
   glPushMatrix();
   glTranslatef(0.0, 0.0, -1.0);
   glRotatef(20.0, 1.0, 0.0, 0.0);
   glRotatef(-30.0, 0.0, 1.0, 0.0);
   glutSolidTeapot(1.0);
   glPopMatrix();
   glDisable(GL_TEXTURE_2D);
   glFlush();
}

static void reshape(int w, int h)
{
   glViewport(0, 0, (GLsizei) w, (GLsizei) h);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   gluPerspective(50.0, (GLfloat) w / (GLfloat) h, 1.0, 40.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
   gluLookAt(0.0, 1.2, 4.5, 0.0, -0.3, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
   glutInitWindowSize(500, 500);
   glutInitWindowPosition(100, 100);
   glutCreateWindow(argv[0]);
   init();
   glutDisplayFunc(display);
   glutReshapeFunc(reshape);
   glutMainLoop();
   return 0;
}
