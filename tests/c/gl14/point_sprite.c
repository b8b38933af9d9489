/*
 * point_sprite.c: GL_ARB_point_sprite, as a particle demo uses it — points
 * drawn as textured squares whose texture coordinates run from 0 to 1
 * across them (glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE)):
 * whole and fractional sizes at whole and fractional positions, nearest and
 * mipmapped sampling, sizes attenuated by distance, additive blending, a
 * second unit whose coordinates are not replaced, sprites cut by the window
 * edge, tiny ones, and plain points once GL_POINT_SPRITE is off again.
 */
#include <GL/glut.h>

#define TEX 16

static GLuint textures[2];

/* A disc fading to transparent at its rim, with a dark cross through it
 * (so the sprite's orientation shows), and a 2x2 checker. */
static void make_textures(void)
{
   static GLubyte disc[TEX][TEX][4];
   static const GLubyte checker[2][2][4] = {
      { { 255, 255, 255, 255 }, { 60, 60, 200, 255 } },
      { { 60, 200, 60, 255 }, { 255, 255, 255, 255 } },
   };
   for (int y = 0; y < TEX; y++) {
      for (int x = 0; x < TEX; x++) {
         float dx = ((float)x + 0.5f) / TEX - 0.5f, dy = ((float)y + 0.5f) / TEX - 0.5f;
         float d = 1.0f - 2.0f * (dx * dx + dy * dy) * 2.0f;
         GLubyte a = (GLubyte)(d <= 0.0f ? 0 : d >= 1.0f ? 255 : d * 255.0f);
         int cross = x == 3 || y == 11;
         disc[y][x][0] = cross ? 40 : 255;
         disc[y][x][1] = cross ? 40 : (GLubyte)(128 + 8 * x);
         disc[y][x][2] = cross ? 40 : (GLubyte)(16 * y);
         disc[y][x][3] = a;
      }
   }
   glGenTextures(2, textures);
   glBindTexture(GL_TEXTURE_2D, textures[0]);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
   gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, TEX, TEX, GL_RGBA, GL_UNSIGNED_BYTE, disc);
   glBindTexture(GL_TEXTURE_2D, textures[1]);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
   glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
}

static void display(void)
{
   GLfloat quadratic[] = { 0.0f, 0.0f, 0.05f };
   GLfloat constant[] = { 1.0f, 0.0f, 0.0f };

   glClearColor(0.1f, 0.1f, 0.15f, 0.0f);
   glClear(GL_COLOR_BUFFER_BIT);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();

   glEnable(GL_TEXTURE_2D);
   glBindTexture(GL_TEXTURE_2D, textures[0]);
   glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
   glEnable(GL_POINT_SPRITE);
   glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);

   /* A row of sizes, whole and fractional, at whole and half-pixel centres:
    * magnified (nearest) and minified (trilinear) alike. */
   static const GLfloat sizes[] = { 1.0f, 2.0f, 3.0f, 4.5f, 7.25f, 9.0f, 12.6f, 16.0f, 24.0f, 33.3f, 48.0f };
   for (int i = 0; i < 11; i++) {
      glPointSize(sizes[i]);
      glBegin(GL_POINTS);
      glColor3f(1.0f, 1.0f, 1.0f);
      glVertex2f(12.0f + 26.0f * (GLfloat)i, 210.0f);
      glColor3f(1.0f, 0.8f, 0.5f);
      glVertex2f(12.5f + 26.0f * (GLfloat)i, 165.5f);
      glEnd();
   }

   /* Additive particles in perspective, their sizes falling with distance. */
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 30.0);
   glMatrixMode(GL_MODELVIEW);
   glEnable(GL_BLEND);
   glBlendFunc(GL_SRC_ALPHA, GL_ONE);
   glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
   glPointParameterf(GL_POINT_SIZE_MAX, 40.0f);
   glPointSize(60.0f);
   glBegin(GL_POINTS);
   for (int i = 0; i < 40; i++) {
      GLfloat t = (GLfloat)i * 0.37f;
      glColor4f(0.4f + 0.015f * (GLfloat)i, 0.6f, 1.0f - 0.02f * (GLfloat)i, 0.8f);
      glVertex3f(-2.2f + 0.11f * (GLfloat)i, -1.2f + 0.5f * (GLfloat)(i % 5) * 0.3f + 0.1f * t,
                 -2.5f - 0.4f * (GLfloat)i);
   }
   glEnd();
   glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, constant);
   glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);
   glDisable(GL_BLEND);

   /* Two units: the checker on unit 1 from the vertex's own coordinates
    * (not replaced: one texel for the whole sprite), the disc on unit 0. */
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
   glActiveTexture(GL_TEXTURE1);
   glEnable(GL_TEXTURE_2D);
   glBindTexture(GL_TEXTURE_2D, textures[1]);
   glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
   glPointSize(20.0f);
   glBegin(GL_POINTS);
   glColor3f(1.0f, 1.0f, 1.0f);
   glMultiTexCoord2f(GL_TEXTURE1, 0.25f, 0.25f);
   glVertex2f(40.0f, 40.0f);
   glMultiTexCoord2f(GL_TEXTURE1, 0.75f, 0.25f);
   glVertex2f(70.3f, 40.0f);
   glEnd();
   /* Now unit 1 replaced too: the checker across each sprite. */
   glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
   glBegin(GL_POINTS);
   glVertex2f(100.0f, 40.0f);
   glVertex2f(130.7f, 41.2f);
   glEnd();
   glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_FALSE);
   glDisable(GL_TEXTURE_2D);
   glActiveTexture(GL_TEXTURE0);

   /* Cut by the window's edges, flat-shaded, under a texture matrix
    * (which replaced coordinates do not go through). */
   glShadeModel(GL_FLAT);
   glMatrixMode(GL_TEXTURE);
   glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
   glMatrixMode(GL_MODELVIEW);
   glPointSize(30.0f);
   glBegin(GL_POINTS);
   glColor3f(0.9f, 0.7f, 1.0f);
   glVertex2f(2.0f, 100.0f);
   glVertex2f(318.5f, 5.0f);
   glEnd();
   glMatrixMode(GL_TEXTURE);
   glLoadIdentity();
   glMatrixMode(GL_MODELVIEW);
   glShadeModel(GL_SMOOTH);
   glColor3f(1.0f, 1.0f, 1.0f);

   /* Sprite on, replacement off: the vertex's coordinates, one texel. */
   glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_FALSE);
   glPointSize(14.0f);
   glBegin(GL_POINTS);
   glTexCoord2f(0.5f, 0.5f);
   glVertex2f(180.0f, 40.0f);
   glEnd();

   /* Sprites off again: legacy points (sizes rounded), one texel each. */
   glDisable(GL_POINT_SPRITE);
   glPointSize(12.6f);
   glBegin(GL_POINTS);
   glTexCoord2f(0.3f, 0.6f);
   glVertex2f(220.0f, 40.0f);
   glTexCoord2f(0.6f, 0.3f);
   glVertex2f(250.5f, 40.5f);
   glEnd();
   glDisable(GL_TEXTURE_2D);
   glPointSize(1.0f);
   glFlush();
}

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
   glutInitWindowSize(320, 240);
   glutCreateWindow(argv[0]);
   make_textures();
   glutDisplayFunc(display);
   glutMainLoop();
   return 0;
}
