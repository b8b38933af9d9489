/* A GLX program that does not use GLUT: chooses a visual and a framebuffer
 * configuration, opens a window, draws a lit sphere into the back buffer,
 * swaps, draws into the front buffer, resizes, and prints what it can observe
 * (GLX answers, GL state, errors, checksums of the window's pixels read back
 * from the X server). Built once against the system's headers and libGL; run
 * on Mesa and on gerel (through the drop-in directory), the outputs must match
 * line for line. */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static Display *dpy;
static Window win;

static void err(const char *what) { printf("%-44s error 0x%04x\n", what, glGetError()); }

static void print_ints(const char *name, GLenum pname, int n) {
    GLint v[4] = {0, 0, 0, 0};
    glGetIntegerv(pname, v);
    printf("%-44s", name);
    for (int i = 0; i < n; i++) printf(" %d", v[i]);
    printf("\n");
}

static unsigned long fnv(unsigned long h, unsigned char b) { return ((h ^ b) * 16777619u) & 0xffffffffu; }

/* The window's pixels as the X server holds them, as RGB, top row first. */
static void print_window(const char *what, int w, int h) {
    XSync(dpy, False);
    XImage *img = XGetImage(dpy, win, 0, 0, w, h, AllPlanes, ZPixmap);
    if (!img) {
        printf("%-44s no image\n", what);
        return;
    }
    unsigned long sum = 1469598103u;
    long lit = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned long p = XGetPixel(img, x, y);
            unsigned char r = (p & img->red_mask) >> 16, g = (p & img->green_mask) >> 8, b = p & img->blue_mask;
            sum = fnv(fnv(fnv(sum, r), g), b);
            lit += (r | g | b) != 0;
        }
    printf("%-44s %08lx (%ld non-black)\n", what, sum, lit);
    XDestroyImage(img);
}

static void print_pixel(const char *what, int x, int y) {
    XSync(dpy, False);
    XImage *img = XGetImage(dpy, win, x, y, 1, 1, AllPlanes, ZPixmap);
    unsigned long p = XGetPixel(img, 0, 0);
    printf("%-44s %lu %lu %lu\n", what, (p & img->red_mask) >> 16, (p & img->green_mask) >> 8, p & img->blue_mask);
    XDestroyImage(img);
}

static unsigned long read_checksum(GLenum buffer, int w, int h) {
    static unsigned char px[320 * 240 * 4];
    glReadBuffer(buffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, px);
    unsigned long sum = 1469598103u; /* top row first, as print_window sums */
    for (int y = h - 1; y >= 0; y--)
        for (int i = 0; i < w * 3; i++) sum = fnv(sum, px[y * w * 3 + i]);
    return sum;
}

/* A lit sphere of quad strips (no GLU/GLUT), perspective. */
static void draw_scene(int w, int h) {
    static const GLfloat pos[] = {1.0f, 1.0f, 1.0f, 0.0f}, spec[] = {1, 1, 1, 1};
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    for (int i = 0; i < 12; i++) {
        float a0 = (float)M_PI * (-0.5f + (float)i / 12), a1 = (float)M_PI * (-0.5f + (float)(i + 1) / 12);
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= 16; j++) {
            float b = 2.0f * (float)M_PI * j / 16;
            glNormal3f(cosf(b) * cosf(a1), sinf(b) * cosf(a1), sinf(a1));
            glVertex3f(1.3f * cosf(b) * cosf(a1), 1.3f * sinf(b) * cosf(a1), 1.3f * sinf(a1));
            glNormal3f(cosf(b) * cosf(a0), sinf(b) * cosf(a0), sinf(a0));
            glVertex3f(1.3f * cosf(b) * cosf(a0), 1.3f * sinf(b) * cosf(a0), 1.3f * sinf(a0));
        }
        glEnd();
    }
    glDisable(GL_LIGHTING);
}

static void wait_for(int type) {
    XEvent e;
    do XNextEvent(dpy, &e);
    while (e.type != type);
}

int main(void) {
    dpy = XOpenDisplay(NULL);
    if (!dpy) {
        printf("no display\n");
        return 1;
    }
    int screen = DefaultScreen(dpy), major = 0, minor = 0, eb, evb, v;
    printf("%-44s %d\n", "glXQueryExtension", glXQueryExtension(dpy, &eb, &evb));
    glXQueryVersion(dpy, &major, &minor);
    printf("%-44s %d\n", "glXQueryVersion >= 1.4", major > 1 || (major == 1 && minor >= 4));

    int ci_attrs[] = {GLX_DOUBLEBUFFER, None}; /* no GLX_RGBA: Mesa answers with an RGBA visual */
    XVisualInfo *ci = glXChooseVisual(dpy, screen, ci_attrs);
    v = -1;
    if (ci) glXGetConfig(dpy, ci, GLX_RGBA, &v);
    printf("%-44s %d %d\n", "visual without GLX_RGBA found, is RGBA", ci != NULL, v);
    XFree(ci);
    int stereo_attrs[] = {GLX_RGBA, GLX_STEREO, None};
    printf("%-44s %d\n", "stereo visual found", glXChooseVisual(dpy, screen, stereo_attrs) != NULL);
    int accum_attrs[] = {GLX_RGBA, GLX_ACCUM_RED_SIZE, 64, None};
    printf("%-44s %d\n", "64-bit accum visual found", glXChooseVisual(dpy, screen, accum_attrs) != NULL);

    int single_attrs[] = {GLX_RGBA, GLX_RED_SIZE, 1, GLX_DEPTH_SIZE, 1, None};
    XVisualInfo *single = glXChooseVisual(dpy, screen, single_attrs);
    v = -1;
    glXGetConfig(dpy, single, GLX_DOUBLEBUFFER, &v);
    printf("%-44s %d\n", "single-buffered visual: GLX_DOUBLEBUFFER", v);
    XFree(single);

    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 1, GLX_GREEN_SIZE, 1, GLX_BLUE_SIZE, 1,
                   GLX_DEPTH_SIZE, 1, None};
    XVisualInfo *vi = glXChooseVisual(dpy, screen, attrs);
    if (!vi) {
        printf("no visual\n");
        return 1;
    }
    printf("%-44s %d %d\n", "visual depth, class", vi->depth, vi->class);
    const int names[] = {GLX_USE_GL, GLX_RGBA, GLX_DOUBLEBUFFER, GLX_STEREO, GLX_RED_SIZE, GLX_GREEN_SIZE,
                         GLX_BLUE_SIZE, GLX_DEPTH_SIZE, GLX_LEVEL};
    printf("%-44s", "glXGetConfig use_gl rgba db stereo r g b z>=24 lvl");
    for (unsigned i = 0; i < sizeof names / sizeof names[0]; i++) {
        v = -1;
        glXGetConfig(dpy, vi, names[i], &v);
        printf(" %d", names[i] == GLX_DEPTH_SIZE ? v >= 24 : v); /* which depth size is the server's choice */
    }
    printf("\n");
    printf("%-44s %d\n", "glXGetConfig(unknown attribute)", glXGetConfig(dpy, vi, 0x7777, &v));
    /* Alpha: none unless asked for (Mesa ranks configurations without it
     * first); a visual taken from Xlib, never chosen, has it. */
    int alpha = -1, size = -1;
    glXGetConfig(dpy, vi, GLX_ALPHA_SIZE, &alpha);
    glXGetConfig(dpy, vi, GLX_BUFFER_SIZE, &size);
    printf("%-44s %d %d\n", "chosen visual: alpha, buffer size", alpha, size);
    int alpha_attrs[] = {GLX_RGBA, GLX_ALPHA_SIZE, 1, GLX_DOUBLEBUFFER, None};
    XVisualInfo *with_alpha = glXChooseVisual(dpy, screen, alpha_attrs);
    alpha = -1;
    if (with_alpha) glXGetConfig(dpy, with_alpha, GLX_ALPHA_SIZE, &alpha);
    printf("%-44s %d\n", "visual asking for alpha: alpha", alpha);
    XFree(with_alpha);
    XVisualInfo default_visual = {.visualid = XVisualIDFromVisual(DefaultVisual(dpy, screen))};
    int count = 0;
    XVisualInfo *from_xlib = XGetVisualInfo(dpy, VisualIDMask, &default_visual, &count);
    alpha = -1;
    if (from_xlib) glXGetConfig(dpy, from_xlib, GLX_ALPHA_SIZE, &alpha);
    printf("%-44s %d\n", "default visual from Xlib: alpha", alpha);
    XFree(from_xlib);

    int fb_attrs[] = {GLX_DOUBLEBUFFER, True, GLX_DEPTH_SIZE, 24, GLX_RED_SIZE, 8, None};
    int n = 0;
    GLXFBConfig *configs = glXChooseFBConfig(dpy, screen, fb_attrs, &n);
    printf("%-44s %d\n", "glXChooseFBConfig(double, depth 24) found", n > 0);
    if (n > 0) {
        int db = -1, depth = -1, type = -1, draw = -1;
        glXGetFBConfigAttrib(dpy, configs[0], GLX_DOUBLEBUFFER, &db);
        glXGetFBConfigAttrib(dpy, configs[0], GLX_DEPTH_SIZE, &depth);
        glXGetFBConfigAttrib(dpy, configs[0], GLX_RENDER_TYPE, &type);
        glXGetFBConfigAttrib(dpy, configs[0], GLX_DRAWABLE_TYPE, &draw);
        printf("%-44s %d %d %d %d\n", "first: double, depth>=24, rgba bit, window bit", db, depth >= 24, type & GLX_RGBA_BIT,
               draw & GLX_WINDOW_BIT);
        int first_alpha = -1;
        glXGetFBConfigAttrib(dpy, configs[0], GLX_ALPHA_SIZE, &first_alpha);
        printf("%-44s %d\n", "first: alpha", first_alpha);
        XVisualInfo *fv = glXGetVisualFromFBConfig(dpy, configs[0]);
        printf("%-44s %d\n", "its visual", fv != NULL);
        XFree(fv);
        XFree(configs);
    }
    int all = 0;
    XFree(glXGetFBConfigs(dpy, screen, &all));
    printf("%-44s %d\n", "glXGetFBConfigs found some", all > 0);

    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, screen), vi->visual, AllocNone);
    swa.event_mask = StructureNotifyMask | ExposureMask;
    swa.background_pixel = 0;
    win = XCreateWindow(dpy, RootWindow(dpy, screen), 0, 0, 320, 240, 0, vi->depth, InputOutput, vi->visual,
                        CWColormap | CWEventMask | CWBackPixel, &swa);
    XMapWindow(dpy, win);
    wait_for(MapNotify);

    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    printf("%-44s %d\n", "glXCreateContext", ctx != NULL);
    printf("%-44s %d\n", "glXMakeCurrent", glXMakeCurrent(dpy, win, ctx));
    printf("%-44s %d %d %d\n", "current context, drawable, display", glXGetCurrentContext() == ctx,
           glXGetCurrentDrawable() == win, glXGetCurrentDisplay() == dpy);
    print_ints("GL_VIEWPORT after first glXMakeCurrent", GL_VIEWPORT, 4);
    print_ints("GL_DOUBLEBUFFER", GL_DOUBLEBUFFER, 1);
    print_ints("GL_ALPHA_BITS", GL_ALPHA_BITS, 1);
    glClearColor(0, 0, 0, 0.25f);
    glClear(GL_COLOR_BUFFER_BIT);
    GLubyte cleared_alpha = 0;
    glReadPixels(0, 0, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, &cleared_alpha);
    printf("%-44s %d\n", "alpha read back after clearing to 0.25", cleared_alpha);
    glClearColor(0, 0, 0, 0);
    print_ints("GL_DRAW_BUFFER", GL_DRAW_BUFFER, 1);
    print_ints("GL_READ_BUFFER", GL_READ_BUFFER, 1);
    glDrawBuffer(GL_FRONT_RIGHT);
    err("glDrawBuffer(GL_FRONT_RIGHT) (mono)");
    glDrawBuffer(0x1234);
    err("glDrawBuffer(bad enum)");
    glReadBuffer(GL_FRONT_AND_BACK);
    err("glReadBuffer(GL_FRONT_AND_BACK)");

    draw_scene(320, 240);
    print_window("window before the swap (back buffer hidden)", 320, 240);
    glXSwapBuffers(dpy, win);
    glFinish();
    print_window("window after glXSwapBuffers", 320, 240);
    printf("%-44s %08lx\n", "glReadPixels(GL_FRONT), top row first", read_checksum(GL_FRONT, 320, 240));
    err("after the frame");

    /* Front-buffer drawing shows at glFlush. */
    glDrawBuffer(GL_FRONT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 10, 40, 30);
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glFlush();
    print_pixel("front-buffer clear, at (20, 240-20)", 20, 240 - 20);
    print_ints("GL_DRAW_BUFFER", GL_DRAW_BUFFER, 1);
    glDrawBuffer(GL_BACK);

    /* The drawable is resized; glViewport follows it. */
    XResizeWindow(dpy, win, 200, 150);
    wait_for(ConfigureNotify);
    glViewport(0, 0, 200, 150);
    draw_scene(200, 150);
    glXSwapBuffers(dpy, win);
    print_window("window after resize to 200x150 and a frame", 200, 150);
    unsigned int qw = 0, qh = 0;
    glXQueryDrawable(dpy, win, GLX_WIDTH, &qw);
    glXQueryDrawable(dpy, win, GLX_HEIGHT, &qh);
    printf("%-44s %u %u\n", "glXQueryDrawable width, height", qw, qh);
    err("after resize");

    printf("%-44s %d\n", "glXMakeCurrent(None, NULL)", glXMakeCurrent(dpy, None, NULL));
    printf("%-44s %d\n", "current context after release", glXGetCurrentContext() != NULL);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    return 0;
}
