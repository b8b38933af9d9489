/* Bad and extreme input through the C ABI (issue 16's findings), one case
 * per run: `bad_input <case>` prints the GL error after each call, then
 * reads a pixel back. Linked against gerel and against Mesa's OSMesa by
 * tests/bad_input.rs, which runs each case under a time limit and compares
 * what the two print (or, where Mesa crashes, what the spec says). */
#define _DEFAULT_SOURCE
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <limits.h>
#include <sys/mman.h>
#include <sys/resource.h>

static unsigned char fb[64*64*4];
static void err(const char *what) { printf("%s: 0x%x\n", what, glGetError()); fflush(stdout); }

/* A buffer of `bytes` that ends where an unmapped page begins: a read past
 * its end is a SIGSEGV. */
static void *page_end(size_t bytes) {
  size_t page = 4096, n = (bytes + page - 1) / page * page;
  unsigned char *p = mmap(NULL, n + page, PROT_READ|PROT_WRITE, MAP_PRIVATE|MAP_ANONYMOUS, -1, 0);
  mprotect(p + n, page, PROT_NONE);
  return p + n - bytes;
}

int main(int argc, char **argv) {
  if (argc < 2) return 2;
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, 64, 64);
  const char *k = argv[1];
  if (!strcmp(k, "pixelmap_usv")) {
    GLushort *v = page_end(16 * sizeof(GLushort));
    glPixelMapusv(GL_PIXEL_MAP_R_TO_R, 1000, v); err("usv 1000");
    GLuint *u = page_end(16 * sizeof(GLuint));
    glPixelMapuiv(GL_PIXEL_MAP_R_TO_R, 1000, u); err("uiv 1000");
  } else if (!strcmp(k, "copy_huge")) {
    glCopyPixels(0, 0, 20000, 20000, GL_COLOR); err("copy 20000");
  } else if (!strcmp(k, "draw_huge")) {
    unsigned char *d = calloc(20000u * 20000u, 1);
    glDrawPixels(20000, 20000, GL_LUMINANCE, GL_UNSIGNED_BYTE, d); err("draw 20000");
  } else if (!strcmp(k, "zoom_huge")) {
    unsigned char d[16] = {0};
    glPixelZoom(1e9f, 1e9f); glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, d); err("zoom 1e9");
    glPixelZoom(NAN, NAN); glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, d); err("zoom nan");
  } else if (!strcmp(k, "windowpos_nan")) {
    unsigned char *d = calloc(100 * 100 * 4, 1);
    glWindowPos2f(NAN, NAN); glDrawPixels(100, 100, GL_RGBA, GL_UNSIGNED_BYTE, d); err("windowpos nan");
  } else if (!strcmp(k, "read_tall")) {
    unsigned char d[64*4];
    glReadPixels(20, 0, 1, INT_MAX, GL_RGBA, GL_UNSIGNED_BYTE, d); err("read INT_MAX");
  } else if (!strcmp(k, "list_self")) {
    glNewList(1, GL_COMPILE); glBegin(GL_TRIANGLES); glCallList(1); glEnd(); glEndList();
    glCallList(1); err("list self");
  } else if (!strcmp(k, "list_self2")) {
    glNewList(1, GL_COMPILE); glCallList(1); glEndList();
    glBegin(GL_TRIANGLES); glCallList(1); glEnd(); err("list self in begin");
  } else if (!strcmp(k, "list_self3")) {
    glNewList(1, GL_COMPILE); glBegin(GL_TRIANGLES); glVertex2f(0,0); glCallList(1); glVertex2f(1,0); glEnd(); glEndList();
    glCallList(1); err("list self 3");
  } else if (!strcmp(k, "list_self4")) {
    glNewList(1, GL_COMPILE); glVertex2f(0,0); glCallList(1); glEndList();
    glBegin(GL_POINTS); glCallList(1); glEnd(); err("list self 4");
  } else if (!strcmp(k, "fbo_stencil_on_depth")) {
    GLuint f, r, col;
    glGenFramebuffers(1, &f); glBindFramebuffer(GL_FRAMEBUFFER, f);
    glGenRenderbuffers(1, &col); glBindRenderbuffer(GL_RENDERBUFFER, col);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 16, 16);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, col);
    glGenRenderbuffers(1, &r); glBindRenderbuffer(GL_RENDERBUFFER, r);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_STENCIL_INDEX8, 16, 16); err("storage");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, r); err("attach");
    printf("status 0x%x\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); err("clear");
    glBegin(GL_TRIANGLES); glVertex2f(0,0); glVertex2f(1,0); glVertex2f(0,1); glEnd(); err("draw");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  } else if (!strcmp(k, "stride_max")) {
    static GLfloat v[9];
    glVertexPointer(3, GL_FLOAT, INT_MAX, v); err("vertex stride INT_MAX");
    glVertexPointer(3, GL_FLOAT, 2048, v); err("vertex stride 2048");
    glVertexPointer(3, GL_FLOAT, 2049, v); err("vertex stride 2049");
    glColorPointer(4, GL_FLOAT, INT_MAX, v); err("color stride INT_MAX");
    glTexCoordPointer(2, GL_FLOAT, INT_MAX, v); err("texcoord stride INT_MAX");
    glNormalPointer(GL_FLOAT, INT_MAX, v); err("normal stride INT_MAX");
  } else if (!strcmp(k, "map_empty_buffer")) {
    GLuint b;
    glGenBuffers(1, &b); glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, 0, NULL, GL_STATIC_DRAW); err("buffer data 0");
    void *p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    printf("mapped %s\n", p ? "a pointer" : "null"); err("map size 0");
  } else if (!strcmp(k, "buffer_oom")) {
    /* A 2 GiB buffer store under a 1 GiB address-space limit:
     * GL_OUT_OF_MEMORY and no store, then a small one is drawn from. */
    GLuint b; GLint size = -1;
    glGenBuffers(1, &b); glBindBuffer(GL_ARRAY_BUFFER, b);
    struct rlimit r = { 1024u << 20, 1024u << 20 }; setrlimit(RLIMIT_AS, &r);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)2048 << 20, NULL, GL_STATIC_DRAW); err("buffer data 2 GiB");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size); printf("size %d\n", size);
    GLfloat quad[8] = {-1, -1, 1, -1, 1, 1, -1, 1};
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW); err("buffer data 32 bytes");
    glVertexPointer(2, GL_FLOAT, 0, 0); glEnableClientState(GL_VERTEX_ARRAY);
    glColor3f(0, 1, 0); glDrawArrays(GL_QUADS, 0, 4); err("drawn");
    GLubyte p[4]; glReadPixels(5, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("pixel: %d %d %d %d\n", p[0], p[1], p[2], p[3]);
  } else if (!strcmp(k, "lists_after_max")) {
    glNewList(0xFFFFFFFFu, GL_COMPILE); glEndList(); err("list 0xffffffff");
    GLuint n = glGenLists(1); err("gen 1");
    printf("gen gives %u, a list: %d\n", n, glIsList(n));
  } else if (!strcmp(k, "limits")) {
    GLint i[4] = {0}; GLfloat f[4] = {0};
    glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, i); err("max client attrib stack"); printf("%d\n", i[0]);
    glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, f); err("aliased point range"); printf("%g %g\n", f[0], f[1]);
    glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, f); err("aliased line range"); printf("%g %g\n", f[0], f[1]);
  } else if (!strcmp(k, "clamps")) {
    GLint i[4] = {0}; GLfloat f[4] = {0};
    glViewport(-100000000, 100000000, 10, 10); glGetIntegerv(GL_VIEWPORT, i); err("viewport");
    printf("%d %d %d %d\n", i[0], i[1], i[2], i[3]);
    glClearColor(2, -1, 0.5f, 3); glGetFloatv(GL_COLOR_CLEAR_VALUE, f); err("clear colour");
    printf("%g %g %g %g\n", f[0], f[1], f[2], f[3]);
    glDepthRange(-1, 2); glGetFloatv(GL_DEPTH_RANGE, f); err("depth range"); printf("%g %g\n", f[0], f[1]);
    glClearDepth(5); glGetFloatv(GL_DEPTH_CLEAR_VALUE, f); err("clear depth"); printf("%g\n", f[0]);
    GLfloat border[4] = {2, -1, 0.5f, 3};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, f); err("border colour");
    printf("%g %g %g %g\n", f[0], f[1], f[2], f[3]);
  } else if (!strcmp(k, "osmesa_bits")) {
    OSMesaContext d = OSMesaCreateContextExt(OSMESA_RGBA, -1, 8, 0, NULL);
    printf("depth -1: %s\n", d ? "a context" : "null");
    if (d) OSMesaDestroyContext(d);
    d = OSMesaCreateContextExt(OSMESA_RGBA, 24, -1, 0, NULL);
    printf("stencil -1: %s\n", d ? "a context" : "null");
    if (d) OSMesaDestroyContext(d);
    d = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, -1, NULL);
    printf("accum -1: %s\n", d ? "a context" : "null");
    if (d) OSMesaDestroyContext(d);
  } else if (!strcmp(k, "long_primitives")) {
    /* Over 65536 vertices between glBegin and glEnd: drawn in pieces, each
     * ending on a whole primitive; the pixels as Mesa's (which flushes its
     * own, smaller, buffer). A hash of the framebuffer after each. */
    static const GLenum modes[] = { GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
      GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON };
    const int n = 100003;
    glShadeModel(GL_SMOOTH);
    for (int m = 0; m < 10; m++) {
      glClear(GL_COLOR_BUFFER_BIT);
      glBegin(modes[m]);
      for (int i = 0; i < n; i++) {
        float t = (float)i / n, a = 6.2831853f * t * 3.0f;
        glColor3f((i % 7) / 7.0f, (i % 11) / 11.0f, t);
        if (modes[m] == GL_TRIANGLE_FAN || modes[m] == GL_POLYGON) {
          if (i == 0) glVertex2f(0.1f, -0.05f); else glVertex2f(0.9f * cosf(a / 3.0f), 0.9f * sinf(a / 3.0f));
        } else if (modes[m] == GL_TRIANGLE_STRIP || modes[m] == GL_QUAD_STRIP) {
          glVertex2f(-0.95f + 1.9f * (i / 2) / (n / 2), (i % 2 ? 0.6f : -0.6f) + 0.3f * sinf(a));
        } else if (modes[m] == GL_TRIANGLES || modes[m] == GL_QUADS) {
          /* Scattered: each triangle or quad spans the window. */
          float u = 0.618034f * i, v = 0.414214f * i;
          glVertex2f(1.8f * (u - floorf(u)) - 0.9f, 1.8f * (v - floorf(v)) - 0.9f);
        } else {
          glVertex2f(0.95f * sinf(a * 1.7f) * cosf(a), 0.95f * cosf(a * 2.3f));
        }
      }
      glEnd();
      unsigned char px[64*64*4];
      glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, px);
      unsigned h = 2166136261u, lit = 0;
      for (int i = 0; i < 64*64*4; i++) h = (h ^ px[i]) * 16777619u;
      for (int i = 0; i < 64*64; i++) lit += px[4*i] | px[4*i+1] | px[4*i+2] ? 1 : 0;
      printf("mode 0x%x: %u pixels lit, hash %08x\n", modes[m], lit, h); err("drawn");
    }
  } else if (!strcmp(k, "gen_lists_huge")) {
    GLuint l = glGenLists(100000000); err("gen lists 10^8"); printf("first %u\n", l);
    printf("is list: %d %d %d\n", glIsList(l), glIsList(l + 99999999), glIsList(l + 100000000));
    glNewList(l + 5, GL_COMPILE); glEndList(); err("list in the block");
    glDeleteLists(l, 4); printf("after delete: %d %d\n", glIsList(l + 3), glIsList(l + 4));
    printf("next: %u\n", glGenLists(2));
    glDeleteLists(l, 100000002); err("delete");
    printf("is list: %d %d\n", glIsList(l + 5), glIsList(l + 100000001));
  } else if (!strcmp(k, "gen_names_huge")) {
    int n = 1 << 22; GLuint *t = malloc(n * sizeof *t);
    glGenTextures(n, t); err("gen textures"); printf("last %u\n", t[n - 1]);
    glBindTexture(GL_TEXTURE_2D, t[5]); printf("is texture: %d %d\n", glIsTexture(t[5]), glIsTexture(t[6]));
    glDeleteTextures(n, t); err("delete textures");
    glGenBuffers(n, t); err("gen buffers"); printf("last %u\n", t[n - 1]);
    glDeleteBuffers(n, t); err("delete buffers");
    free(t);
  } else if (!strcmp(k, "teximage_oom")) {
    /* 4096² images under a 1 GiB address-space limit: GL_OUT_OF_MEMORY
     * within a few dozen (Mesa at the 8th or so, gerel later: its images
     * are smaller), then the context draws on. */
    int n = 4096, i, oom = 0; void *px = calloc((size_t)n * n, 4);
    GLuint t[64];
    struct rlimit r = { 1024u << 20, 1024u << 20 }; setrlimit(RLIMIT_AS, &r);
    for (i = 0; i < 64 && !oom; i++) {
      glGenTextures(1, &t[i]); glBindTexture(GL_TEXTURE_2D, t[i]);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
      oom = glGetError() == GL_OUT_OF_MEMORY;
    }
    printf("out of memory before 64 images: %s\n", oom ? "yes" : "no");
    glDeleteTextures(i, t); free(px); err("deleted");
    GLubyte red[4] = {255, 0, 0, 255};
    glBindTexture(GL_TEXTURE_2D, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red); err("small image");
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS); glTexCoord2f(0, 0); glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1); glEnd();
    GLubyte p[4]; glReadPixels(5, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("drawn: %d %d %d %d\n", p[0], p[1], p[2], p[3]);
  } else if (!strcmp(k, "auto_normal")) {
    GLfloat pts[3*2*2] = {0,0,0, 1,0,0, 0,1,0, 1,1,0};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 1, 0, 1, 3, 4, pts); err("map2 order 1");
    glEnable(GL_MAP2_VERTEX_3); glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(4, 0, 1, 4, 0, 1); glEvalMesh2(GL_FILL, 0, 4, 0, 4); err("evalmesh");
    glBegin(GL_TRIANGLES); glVertex2f(0,0); glVertex2f(1,0); glVertex2f(0,1); glEnd(); err("draw after");
  } else if (!strcmp(k, "pixelmap_list")) {
    GLfloat v[4] = {0};
    glNewList(1, GL_COMPILE); glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1 << 30, v); glEndList(); err("pixelmap in list");
    glCallList(1); err("list run");
  }
  unsigned char p[4]; glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p); err("read after");
  OSMesaDestroyContext(c);
  return 0;
}
