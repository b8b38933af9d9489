/*
 * pixels.c — the raster position and pixel rectangles, as the textbooks
 * introduce them: the letter F drawn with glBitmap (three times, the raster
 * position advancing), a checkerboard image with glDrawPixels, copies of it
 * with glCopyPixels (one through a red-only pixel transfer), and depth-tested
 * images in and behind a lit sphere.
 */
#include <GL/glut.h>

#define CHECK 64
static GLubyte image[CHECK][CHECK][4];
static GLubyte rgb[CHECK][CHECK][3];

static GLubyte letter_f[24] = {
   0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0x00,
   0xff, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0xc0, 0xff, 0xc0
};

static void init(void)
{
   int i, j;
   GLfloat light_position[] = { 1.0, 1.0, 1.0, 0.0 };
   for (i = 0; i < CHECK; i++)
      for (j = 0; j < CHECK; j++) {
         int c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255;
         image[i][j][0] = (GLubyte) c;
         image[i][j][1] = (GLubyte) (i * 4);
         image[i][j][2] = (GLubyte) (j * 4);
         image[i][j][3] = 255;
         rgb[i][j][0] = (GLubyte) (255 - c);
         rgb[i][j][1] = (GLubyte) (j * 4);
         rgb[i][j][2] = 128;
      }
   glClearColor(0.1, 0.1, 0.1, 0.0);
   glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
   glLightfv(GL_LIGHT0, GL_POSITION, light_position);
   glEnable(GL_LIGHT0);
   glEnable(GL_NORMALIZE);
}

static void display(void)
{
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

   /* The letter F, three times: each glBitmap moves the raster position. */
   glColor3f(1.0, 0.9, 0.2);
   glRasterPos2i(20, 440);
   glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, letter_f);
   glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, letter_f);
   glColor3f(0.3, 0.8, 1.0); /* the raster colour was fixed at glRasterPos */
   glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, letter_f);
   glRasterPos2f(80.5, 440.25);
   glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, letter_f);

   /* The image, a copy of it, and a copy with only its red kept. */
   glRasterPos2i(20, 300);
   glDrawPixels(CHECK, CHECK, GL_RGBA, GL_UNSIGNED_BYTE, image);
   glRasterPos2i(100, 300);
   glCopyPixels(20, 300, CHECK, CHECK, GL_COLOR);
   glPixelTransferf(GL_GREEN_SCALE, 0.0);
   glPixelTransferf(GL_BLUE_SCALE, 0.0);
   glRasterPos2i(180, 300);
   glCopyPixels(20, 300, CHECK, CHECK, GL_COLOR);
   glPixelTransferf(GL_GREEN_SCALE, 1.0);
   glPixelTransferf(GL_BLUE_SCALE, 1.0);

   /* A lit sphere in front of a depth-tested image half-way into it. */
   glEnable(GL_DEPTH_TEST);
   glEnable(GL_LIGHTING);
   glPushMatrix();
   glTranslatef(250.0, 130.0, 0.0);
   glScalef(90.0, 90.0, 90.0);
   glutSolidSphere(1.0, 32, 24);
   glPopMatrix();
   glDisable(GL_LIGHTING);
   glRasterPos3f(160.0, 60.0, 0.0);
   glDrawPixels(CHECK, CHECK, GL_RGBA, GL_UNSIGNED_BYTE, image);
   glRasterPos3f(260.0, 90.0, 50.0);
   glDrawPixels(CHECK, CHECK, GL_RGB, GL_UNSIGNED_BYTE, rgb);
   glDisable(GL_DEPTH_TEST);
   glFlush();
}

static void reshape(int w, int h)
{
   glViewport(0, 0, (GLsizei) w, (GLsizei) h);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glOrtho(0.0, (GLdouble) w, 0.0, (GLdouble) h, -200.0, 200.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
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
