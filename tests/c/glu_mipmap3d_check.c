/*
 * glu_mipmap3d_check.c: gluBuild3DMipmaps and gluBuild3DMipmapLevels of
 * 8-bit images — sides that are powers of two and sides that are not
 * (scaled up and down), slabs and columns one texel wide or high, depth 1,
 * one to four components, skipped pixels, rows and images, a level range
 * — and the errors for bad arguments. Prints each call's return code and
 * GL error, then each level's size and a hash of its texels read back: the
 * levels must be libGLU's byte for byte.
 *
 * Left out, as libGLU's behaviour is undefined there (see src/glu/mipmap3d.rs):
 * levels whose rows are narrower than the unpack alignment (RGB and
 * luminance images are built at alignment 1 or 2 here), and chains with
 * two levels one texel high while deeper than 1.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

#define IN_BYTES 65536

static unsigned char input[IN_BYTES];
static unsigned char level[4 * 64 * 64 * 64];

static unsigned long hash(const unsigned char *p, size_t n)
{
   unsigned long h = 1469598103934665603UL;
   for (size_t i = 0; i < n; i++) {
      h ^= p[i];
      h *= 1099511628211UL;
   }
   return h;
}

static int components(GLenum format)
{
   switch (format) {
   case GL_RGBA: return 4;
   case GL_RGB: return 3;
   case GL_LUMINANCE_ALPHA: return 2;
   default: return 1;
   }
}

/* Every level the texture has: its size and a hash of its texels. */
static void levels(GLuint tex, GLenum format)
{
   glBindTexture(GL_TEXTURE_3D, tex);
   glPixelStorei(GL_PACK_ALIGNMENT, 1);
   for (int l = 0; l < 12; l++) {
      GLint w = 0, h = 0, d = 0;
      glGetTexLevelParameteriv(GL_TEXTURE_3D, l, GL_TEXTURE_WIDTH, &w);
      glGetTexLevelParameteriv(GL_TEXTURE_3D, l, GL_TEXTURE_HEIGHT, &h);
      glGetTexLevelParameteriv(GL_TEXTURE_3D, l, GL_TEXTURE_DEPTH, &d);
      if (w == 0)
         continue;
      size_t n = (size_t)w * h * d * components(format);
      memset(level, 0xAB, n);
      glGetTexImage(GL_TEXTURE_3D, l, format, GL_UNSIGNED_BYTE, level);
      printf("  level %d: %dx%dx%d %016lx\n", l, w, h, d, hash(level, n));
   }
   printf("  GL error 0x%x\n", glGetError());
}

static GLuint fresh_texture(void)
{
   GLuint tex;
   glGenTextures(1, &tex);
   glBindTexture(GL_TEXTURE_3D, tex);
   return tex;
}

static void build(const char *name, GLenum format, int w, int h, int d, int alignment)
{
   glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
   GLuint tex = fresh_texture();
   GLint rc = gluBuild3DMipmaps(GL_TEXTURE_3D, components(format), w, h, d, format, GL_UNSIGNED_BYTE, input);
   printf("%s: %dx%dx%d align %d -> %d\n", name, w, h, d, alignment, rc);
   levels(tex, format);
   glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static void build_levels(int user, int base, int max)
{
   GLuint tex = fresh_texture();
   GLint rc = gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 8, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, user, base, max,
                                     input);
   printf("levels user %d base %d max %d -> %d\n", user, base, max, rc);
   levels(tex, GL_RGBA);
}

int main(void)
{
   static unsigned char buffer[64 * 64 * 4];
   OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
   if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 64, 64)) {
      printf("no context\n");
      return 1;
   }
   unsigned int seed = 4242u;
   for (int i = 0; i < IN_BYTES; i++) {
      seed = seed * 1103515245u + 12345u;
      input[i] = (unsigned char)(seed >> 16);
   }

   build("rgba cube", GL_RGBA, 4, 4, 4, 4);
   build("rgba box", GL_RGBA, 8, 4, 2, 4);
   build("rgba shrunk and grown", GL_RGBA, 5, 3, 7, 4);
   build("rgba grown", GL_RGBA, 6, 6, 6, 4);
   build("rgba shrunk", GL_RGBA, 13, 11, 9, 4);
   build("rgb", GL_RGB, 4, 4, 4, 1);
   build("rgb scaled", GL_RGB, 7, 5, 3, 1);
   build("luminance", GL_LUMINANCE, 16, 8, 4, 1);
   build("luminance alpha scaled", GL_LUMINANCE_ALPHA, 3, 5, 2, 2);
   build("rgba column", GL_RGBA, 1, 1, 8, 4);
   build("rgba flat", GL_RGBA, 8, 8, 1, 4);
   build("rgba thin", GL_RGBA, 2, 8, 4, 4);
   build("rgba slab", GL_RGBA, 8, 2, 4, 4);

   /* Skipped pixels, rows and images, rows padded to the alignment. */
   glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
   glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
   glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
   build("rgba skips", GL_RGBA, 4, 4, 4, 2);
   build("rgba skips scaled", GL_RGBA, 5, 6, 3, 2);
   glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
   glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
   glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);

   build_levels(0, 0, 3);
   build_levels(0, 1, 2);
   build_levels(2, 2, 5);
   build_levels(1, 0, 2);
   build_levels(0, 2, 1);
   build_levels(0, 0, 4);

   printf("zero width -> %d\n", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, input));
   printf("bad format -> %d\n", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, 0x1234, GL_UNSIGNED_BYTE, input));
   printf("bitmap -> %d\n", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_COLOR_INDEX, GL_BITMAP, input));
   printf("packed mismatch -> %d\n",
          gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE_3_3_2, input));
   printf("levels zero depth -> %d\n",
          gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 0, input));
   printf("GL error 0x%x\n", glGetError());
   OSMesaDestroyContext(ctx);
   return 0;
}
