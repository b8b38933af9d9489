/*
 * glu_scale_check.c: gluScaleImage for every format and type libGLU takes,
 * enlarging, shrinking, halving exactly and both at once, under the default
 * pixel-store modes and under unusual ones (alignment, row length, skips,
 * swapped bytes, LSB-first bitmaps), into and out of other types. Prints the
 * return code and a hash of the whole output buffer (filled with 0xAB
 * first, so the bytes it must not touch count too) for each case: the
 * output must be libGLU's byte for byte.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

#define IN_BYTES 8192
#define OUT_BYTES 16384

static unsigned char input[IN_BYTES];
static unsigned char output[OUT_BYTES];

static unsigned long hash(const unsigned char *p, size_t n)
{
   unsigned long h = 1469598103934665603UL;
   for (size_t i = 0; i < n; i++) {
      h ^= p[i];
      h *= 1099511628211UL;
   }
   return h;
}

/* Bytes, or floats in [0, 1] (and up to 255 for colour indices): libGLU
 * converts out-of-range floats with C's undefined conversion. */
static void fill_input(GLenum type, GLenum format)
{
   unsigned int seed = 12345u;
   for (int i = 0; i < IN_BYTES; i++) {
      seed = seed * 1103515245u + 12345u;
      input[i] = (unsigned char)(seed >> 16);
   }
   if (type == GL_FLOAT) {
      float *f = (float *)input;
      for (int i = 0; i < IN_BYTES / 4; i++)
         f[i] = format == GL_COLOR_INDEX ? (float)(input[i] % 200) : (float)input[i] / 255.0f;
   }
}

static void modes(int unusual)
{
   glPixelStorei(GL_UNPACK_ALIGNMENT, unusual ? 8 : 4);
   glPixelStorei(GL_UNPACK_ROW_LENGTH, unusual ? 11 : 0);
   glPixelStorei(GL_UNPACK_SKIP_ROWS, unusual ? 2 : 0);
   glPixelStorei(GL_UNPACK_SKIP_PIXELS, unusual ? 3 : 0);
   glPixelStorei(GL_UNPACK_SWAP_BYTES, unusual);
   glPixelStorei(GL_UNPACK_LSB_FIRST, unusual);
   glPixelStorei(GL_PACK_ALIGNMENT, unusual ? 2 : 4);
   glPixelStorei(GL_PACK_ROW_LENGTH, unusual ? 9 : 0);
   glPixelStorei(GL_PACK_SKIP_ROWS, unusual ? 1 : 0);
   glPixelStorei(GL_PACK_SKIP_PIXELS, unusual ? 2 : 0);
   glPixelStorei(GL_PACK_SWAP_BYTES, unusual);
   glPixelStorei(GL_PACK_LSB_FIRST, unusual);
}

static void scale(const char *what, GLenum format, GLenum typein, GLenum typeout, int wi, int hi, int wo, int ho)
{
   memset(output, 0xAB, sizeof output);
   GLint rc = gluScaleImage(format, wi, hi, typein, input, wo, ho, typeout, output);
   printf("%s fmt %#x in %#x %dx%d out %#x %dx%d: rc %d hash %016lx\n", what, format, typein, wi, hi, typeout, wo,
          ho, rc, hash(output, sizeof output));
}

int main(void)
{
   static const GLenum formats[] = { GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB, GL_RGBA, GL_BGRA, GL_ALPHA, GL_COLOR_INDEX };
   static const GLenum types[] = {
      GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_BITMAP,
      GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV,
      GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1,
      GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV,
      GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV,
   };
   static const int sizes[][4] = { { 5, 3, 8, 8 }, { 8, 6, 4, 3 }, { 7, 5, 3, 2 }, { 3, 3, 7, 2 }, { 1, 1, 3, 3 } };
   static GLubyte pixel[4 * 4 * 4];
   OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
   if (!ctx || !OSMesaMakeCurrent(ctx, pixel, GL_UNSIGNED_BYTE, 4, 4)) {
      printf("no context\n");
      return 1;
   }
   for (int unusual = 0; unusual < 2; unusual++) {
      modes(unusual);
      for (unsigned f = 0; f < sizeof formats / sizeof formats[0]; f++) {
         for (unsigned t = 0; t < sizeof types / sizeof types[0]; t++) {
            fill_input(types[t], formats[f]);
            for (unsigned s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
               scale(unusual ? "unusual" : "default", formats[f], types[t], types[t], sizes[s][0], sizes[s][1],
                     sizes[s][2], sizes[s][3]);
            }
         }
      }
   }
   /* Across types: bytes to floats and back, shorts to bytes, packed to plain. */
   modes(0);
   fill_input(GL_UNSIGNED_BYTE, GL_RGB);
   scale("cross", GL_RGB, GL_UNSIGNED_BYTE, GL_FLOAT, 6, 4, 9, 5);
   scale("cross", GL_RGBA, GL_SHORT, GL_UNSIGNED_BYTE, 6, 4, 4, 7);
   scale("cross", GL_RGB, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_BYTE, 6, 4, 3, 2);
   scale("cross", GL_RGBA, GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT_4_4_4_4_REV, 6, 4, 5, 5);
   scale("cross", GL_LUMINANCE, GL_INT, GL_BITMAP, 16, 4, 13, 3);
   fill_input(GL_FLOAT, GL_RGBA);
   scale("cross", GL_RGBA, GL_FLOAT, GL_UNSIGNED_INT_10_10_10_2, 6, 4, 3, 8);
   /* What is refused, and the zero and negative sizes. */
   scale("error", GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_BYTE, 4, 4, 2, 2);
   scale("error", GL_RGB, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT_8_8_8_8, 4, 4, 2, 2);
   scale("error", GL_RGB, GL_DOUBLE, GL_UNSIGNED_BYTE, 4, 4, 2, 2);
   scale("error", GL_INTENSITY, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, 4, 4, 2, 2);
   scale("error", GL_RGB, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, -1, 4, 2, 2);
   scale("error", GL_RGB, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, 0, 4, 2, 2);
   scale("error", GL_RGB, GL_DOUBLE, GL_UNSIGNED_BYTE, 4, 4, 0, 2);
   /* gluBuild2DMipmaps of an image under unusual unpack modes: each level
    * read back, and the modes left as they were. */
   modes(0);
   glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
   glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
   glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
   glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
   fill_input(GL_UNSIGNED_BYTE, GL_RGB);
   GLuint tex;
   glGenTextures(1, &tex);
   glBindTexture(GL_TEXTURE_2D, tex);
   GLint rc = gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 6, 5, GL_RGB, GL_UNSIGNED_BYTE, input);
   GLint row_length = -1;
   glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row_length);
   printf("build2d rc %d, unpack row length after %d\n", rc, row_length);
   for (int level = 0; level < 5; level++) {
      GLint w = 0, h = 0;
      glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
      glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &h);
      memset(output, 0xAB, sizeof output);
      glGetTexImage(GL_TEXTURE_2D, level, GL_RGB, GL_UNSIGNED_BYTE, output);
      printf("build2d level %d: %dx%d hash %016lx\n", level, w, h, hash(output, sizeof output));
   }
   /* gluBuild1DMipmaps and gluBuild1DMipmapLevels: every level read back. */
   static const struct { GLenum format, type; int width, unusual; } rows[] = {
      { GL_RGB, GL_UNSIGNED_BYTE, 6, 0 },   { GL_LUMINANCE, GL_SHORT, 13, 0 },
      { GL_RGBA, GL_FLOAT, 5, 0 },          { GL_LUMINANCE_ALPHA, GL_UNSIGNED_INT, 16, 0 },
      { GL_RGBA, GL_UNSIGNED_BYTE, 9, 1 },  { GL_ALPHA, GL_UNSIGNED_SHORT, 3, 1 },
   };
   glBindTexture(GL_TEXTURE_2D, 0);
   for (unsigned r = 0; r < sizeof rows / sizeof rows[0]; r++) {
      modes(rows[r].unusual);
      glPixelStorei(GL_PACK_SWAP_BYTES, 0);
      fill_input(rows[r].type, rows[r].format);
      GLuint t1;
      glGenTextures(1, &t1);
      glBindTexture(GL_TEXTURE_1D, t1);
      rc = gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, rows[r].width, rows[r].format, rows[r].type, input);
      printf("build1d %u rc %d\n", r, rc);
      for (int level = 0; level < 6; level++) {
         GLint w = 0;
         glGetTexLevelParameteriv(GL_TEXTURE_1D, level, GL_TEXTURE_WIDTH, &w);
         memset(output, 0xAB, sizeof output);
         glGetTexImage(GL_TEXTURE_1D, level, GL_RGBA, GL_UNSIGNED_BYTE, output);
         printf("build1d %u level %d: %d hash %016lx\n", r, level, w, hash(output, sizeof output));
      }
      glDeleteTextures(1, &t1);
   }
   modes(0);
   fill_input(GL_UNSIGNED_BYTE, GL_RGB);
   GLuint t2;
   glGenTextures(1, &t2);
   glBindTexture(GL_TEXTURE_1D, t2);
   printf("levels rc %d\n", gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGB, 8, GL_RGB, GL_UNSIGNED_BYTE, 1, 2, 3, input));
   for (int level = 0; level < 5; level++) {
      GLint w = 0;
      glGetTexLevelParameteriv(GL_TEXTURE_1D, level, GL_TEXTURE_WIDTH, &w);
      memset(output, 0xAB, sizeof output);
      glGetTexImage(GL_TEXTURE_1D, level, GL_RGB, GL_UNSIGNED_BYTE, output);
      printf("levels level %d: %d hash %016lx\n", level, w, hash(output, sizeof output));
   }
   printf("levels not a power of two rc %d\n",
          gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGB, 6, GL_RGB, GL_UNSIGNED_BYTE, 0, 0, 2, input));
   printf("levels base below user rc %d\n",
          gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGB, 8, GL_RGB, GL_UNSIGNED_BYTE, 1, 0, 2, input));
   printf("build1d stencil rc %d\n", gluBuild1DMipmaps(GL_TEXTURE_1D, 1, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, input));
   printf("build1d width 0 rc %d\n", gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 0, GL_RGB, GL_UNSIGNED_BYTE, input));
   printf("build1d 565 rgba rc %d\n",
          gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, input));
   /* gluBuild2DMipmapLevels: a chain from level 1, levels 2..3 uploaded; a
    * side that is no power of two; the level checks. */
   modes(0);
   fill_input(GL_UNSIGNED_BYTE, GL_RGBA);
   static const int shapes[][5] = { { 8, 4, 1, 2, 3 }, { 12, 4, 0, 0, 2 }, { 4, 16, 2, 2, 6 } };
   for (unsigned k = 0; k < sizeof shapes / sizeof shapes[0]; k++) {
      GLuint t3;
      glGenTextures(1, &t3);
      glBindTexture(GL_TEXTURE_2D, t3);
      rc = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, shapes[k][0], shapes[k][1], GL_RGBA, GL_UNSIGNED_BYTE,
                                  shapes[k][2], shapes[k][3], shapes[k][4], input);
      printf("levels2d %u rc %d\n", k, rc);
      for (int level = 0; level < 7; level++) {
         GLint w = 0, h = 0;
         glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
         glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &h);
         memset(output, 0xAB, sizeof output);
         glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE, output);
         printf("levels2d %u level %d: %dx%d hash %016lx\n", k, level, w, h, hash(output, sizeof output));
      }
      glDeleteTextures(1, &t3);
   }
   printf("levels2d max past the chain rc %d\n",
          gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 4, input));
   printf("levels2d bad format rc %d\n",
          gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 0, 4, GL_INTENSITY, GL_UNSIGNED_BYTE, 0, 0, 1, input));
   OSMesaDestroyContext(ctx);
   return 0;
}
