/* The OSMesa API, as a program sees it: every call's return value and
 * outputs, and checksums of what lands in the caller's buffers, printed one
 * per line. tests/c_api.rs links this once against gerel and once against
 * Mesa's libOSMesa.so.8 and compares the two outputs line by line.
 * Left out: OSMESA_BGR, which Mesa 22's gallium OSMesa refuses and gerel
 * takes, and OSMESA_RGB, where llvmpipe writes 4 bytes for each 3-byte pixel
 * it draws (a Mesa bug; gerel's RGB and BGR are checked against its RGBA in
 * src/capi/osmesa.rs). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 37
#define H 23

static unsigned long checksum(const unsigned char *p, size_t n)
{
    unsigned long h = 5381;
    for (size_t i = 0; i < n; i++)
        h = h * 33 + p[i];
    return h;
}

/* A lit, depth-tested scene: two overlapping triangles at different depths. */
static void draw(void)
{
    static const GLfloat position[] = {1, 2, 3, 0};
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClearStencil(5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex3f(-0.9f, -0.8f, 0.5f);
    glVertex3f(0.8f, -0.6f, 0.5f);
    glVertex3f(0.1f, 0.9f, 0.5f);
    glNormal3f(0.6f, 0, 0.8f);
    glVertex3f(-0.5f, 0.7f, -0.3f);
    glVertex3f(-0.2f, -0.9f, 0.9f);
    glVertex3f(0.9f, 0.2f, -0.7f);
    glEnd();
    glFinish();
}

static void ints(const char *what)
{
    GLint v[8];
    const GLint names[8] = {OSMESA_WIDTH, OSMESA_HEIGHT, OSMESA_FORMAT, OSMESA_TYPE, OSMESA_ROW_LENGTH, OSMESA_Y_UP};
    for (int i = 0; i < 6; i++) {
        v[i] = -99;
        OSMesaGetIntegerv(names[i], &v[i]);
    }
    printf("%s: width %d height %d format %d type %d row_length %d y_up %d\n", what, v[0], v[1], v[2], v[3], v[4], v[5]);
}

/* Render into a buffer of `format`, with row length `row` (0: none) and y up or down. */
static void render(GLenum format, int bpp, int depth, int stencil, int row, int y_up)
{
    OSMesaContext ctx = OSMesaCreateContextExt(format, depth, stencil, 0, NULL);
    printf("format %d depth %d stencil %d: context %s\n", (int)format, depth, stencil, ctx ? "made" : "NULL");
    if (!ctx)
        return;
    int stride = row > W ? row : W;
    size_t size = (size_t)stride * H * bpp;
    unsigned char *buf = malloc(size);
    memset(buf, 0xAB, size);
    GLboolean ok = OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H);
    printf("  make current %d, current is ctx %d\n", ok, OSMesaGetCurrentContext() == ctx);
    if (!ok) {
        /* Mesa's OSMesa calls dereference the current context without checking. */
        OSMesaDestroyContext(ctx);
        free(buf);
        return;
    }
    if (row)
        OSMesaPixelStore(OSMESA_ROW_LENGTH, row);
    OSMesaPixelStore(OSMESA_Y_UP, y_up);
    ints("  integers");
    printf("  before any drawing %lu\n", checksum(buf, size));
    draw();
    printf("  buffer after glFinish %lu\n", checksum(buf, size));
    GLint w = -1, h = -1, f = -1, bpv = -1;
    void *p = NULL;
    GLboolean got = OSMesaGetColorBuffer(ctx, &w, &h, &f, &p);
    printf("  color buffer %d: %dx%d format %d, the caller's %d\n", got, w, h, f, p == buf);
    got = OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &p);
    printf("  depth buffer %d: %dx%d, %d bytes per value, %s\n", got, w, h, bpv, p ? "a pointer" : "NULL");
    if (got && p)
        printf("  depth values %lu\n", checksum(p, (size_t)w * h * bpv));
    if (got && p) {
        /* The copy follows each flush. */
        glClearDepth(0.25);
        glClearStencil(9);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glFlush();
        printf("  depth values after a clear and flush %lu\n", checksum(p, (size_t)w * h * bpv));
    }
    GLint bits[2];
    glGetIntegerv(GL_DEPTH_BITS, &bits[0]);
    glGetIntegerv(GL_STENCIL_BITS, &bits[1]);
    printf("  GL_DEPTH_BITS %d GL_STENCIL_BITS %d error %d\n", bits[0], bits[1], (int)glGetError());
    OSMesaDestroyContext(ctx);
    printf("  after destroy, current is NULL %d\n", OSMesaGetCurrentContext() == NULL);
    free(buf);
}

int main(void)
{
    setvbuf(stdout, NULL, _IOLBF, 0);
    render(OSMESA_RGBA, 4, 24, 8, 0, 1);
    render(OSMESA_RGBA, 4, 24, 0, 0, 0);
    render(OSMESA_BGRA, 4, 0, 8, 45, 1);
    render(OSMESA_ARGB, 4, 0, 0, 0, 1);
    render(OSMESA_RGBA, 4, 24, 8, 40, 0);
    render(OSMESA_COLOR_INDEX, 1, 24, 8, 0, 1);
    render(OSMESA_RGB_565, 2, 24, 8, 0, 1);

    /* OSMesaCreateContext is Ext(format, 24, 8, 0). */
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    unsigned char *buf = calloc(W * H, 4);
    GLint w, h, f;
    void *p;
    /* (Mesa's OSMesaGetDepthBuffer crashes before a first OSMesaMakeCurrent; gerel's returns false.) */
    printf("before make current: color buffer %d\n", OSMesaGetColorBuffer(ctx, &w, &h, &f, &p));
    printf("make current: bad type %d, zero width %d, null buffer %d, good %d\n",
           OSMesaMakeCurrent(ctx, buf, GL_FLOAT + 1, W, H), OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 0, H),
           OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, W, H), OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H));
    ints("integers, defaults");
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    printf("viewport %d %d %d %d\n", viewport[0], viewport[1], viewport[2], viewport[3]);
    GLint max = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max);
    printf("max width at least 4096: %d\n", max >= 4096);
    /* OSMesa's own names come back as themselves; GL names as something that
     * works (Mesa's is a dispatch stub, not glGetIntegerv's own address). Mesa
     * also makes up stubs for GL names that do not exist; gerel returns NULL. */
    printf("proc addresses: OSMesaGetDepthBuffer %d, OSMesaMakeCurrent %d\n",
           (void *)OSMesaGetProcAddress("OSMesaGetDepthBuffer") == (void *)OSMesaGetDepthBuffer,
           (void *)OSMesaGetProcAddress("OSMesaMakeCurrent") == (void *)OSMesaMakeCurrent);
    {
        typedef void (*GetIntegerv)(GLenum, GLint *);
        GetIntegerv get = (GetIntegerv)OSMesaGetProcAddress("glGetIntegerv");
        GLint vp[4] = {0};
        if (get)
            get(GL_VIEWPORT, vp);
        printf("glGetIntegerv looked up: %d, viewport through it %d %d %d %d\n", get != NULL, vp[0], vp[1], vp[2], vp[3]);
    }
    OSMesaColorClamp(GL_TRUE);
    draw();
    printf("after OSMesaColorClamp, buffer %lu error %d\n", checksum(buf, W * H * 4), (int)glGetError());
    printf("release: %d, current is NULL %d\n", OSMesaMakeCurrent(NULL, NULL, 0, 0, 0), OSMesaGetCurrentContext() == NULL);
    OSMesaDestroyContext(ctx);
    free(buf);

    /* OSMesaCreateContextAttribs: Mesa's attribute checks. */
    const int good[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                        OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 1,
                        OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    const int bad_format[] = {OSMESA_FORMAT, 0x1234, 0};
    const int negative_depth[] = {OSMESA_DEPTH_BITS, -1, 0};
    const int bad_profile[] = {OSMESA_PROFILE, 0x99, 0};
    const int bad_major[] = {OSMESA_CONTEXT_MAJOR_VERSION, 0, 0};
    const int *lists[] = {good, bad_format, negative_depth, bad_profile, bad_major};
    for (int i = 0; i < 5; i++) {
        ctx = OSMesaCreateContextAttribs(lists[i], NULL);
        printf("attribs %d: %s\n", i, ctx ? "made" : "NULL");
        if (ctx) {
            buf = calloc(W * H, 4);
            OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H);
            draw();
            printf("  buffer %lu\n", checksum(buf, W * H * 4));
            OSMesaDestroyContext(ctx);
            free(buf);
        }
    }
    return 0;
}
