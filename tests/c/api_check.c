/* Exercises the GL 1.3 commands through the C ABI and prints what a program can
 * observe: glGetError after each misuse, queried state, and checksums of read
 * pixels. Linked once against gerel and once against Mesa's libOSMesa, the two
 * outputs must be identical line for line. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 48

static void err(const char *what) { printf("%-40s error 0x%04x\n", what, glGetError()); }

static unsigned long checksum(const unsigned char *p, size_t n) {
    unsigned long h = 1469598103u;
    for (size_t i = 0; i < n; i++) h = (h ^ p[i]) * 16777619u;
    return h & 0xffffffffu;
}

static void print_floats(const char *name, GLenum pname, int n) {
    GLfloat v[16];
    memset(v, 0, sizeof v);
    glGetFloatv(pname, v);
    printf("%-40s", name);
    for (int i = 0; i < n; i++) printf(" %.9g", v[i]);
    printf("\n");
}

static void print_ints(const char *name, GLenum pname, int n) {
    GLint v[16];
    memset(v, 0, sizeof v);
    glGetIntegerv(pname, v);
    printf("%-40s", name);
    for (int i = 0; i < n; i++) printf(" %d", v[i]);
    printf("\n");
}

static void errors(void) {
    int i;
    glGetError();
    glBegin(0x1234); err("glBegin(bad mode)");
    glEnd(); err("glEnd outside glBegin");
    glBegin(GL_TRIANGLES); glBegin(GL_POINTS); err("glBegin inside glBegin"); glEnd(); err("glEnd after nested begin");
    glBegin(GL_POINTS); glMatrixMode(GL_PROJECTION); err("glMatrixMode inside glBegin"); glEnd();
    glBegin(GL_POINTS); { GLint v[4]; glGetIntegerv(GL_MATRIX_MODE, v); } err("glGet inside glBegin"); glEnd();
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 31; i++) glPushMatrix();
    err("31 pushes of the modelview stack");
    glPushMatrix(); err("32nd push (overflow)");
    for (i = 0; i < 31; i++) glPopMatrix();
    err("31 pops");
    glPopMatrix(); err("pop of the last matrix (underflow)");
    glMatrixMode(GL_PROJECTION);
    for (i = 0; i < 32; i++) glPushMatrix();
    err("32 projection pushes");
    for (i = 0; i < 31; i++) glPopMatrix();
    glMatrixMode(GL_TEXTURE);
    for (i = 0; i < 9; i++) glPushMatrix();
    err("9 texture pushes");
    glPushMatrix(); err("10th texture push");
    for (i = 0; i < 9; i++) glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glMatrixMode(0x1703); err("glMatrixMode(bad)");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100.0f); err("spot cutoff 100");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129.0f); err("spot exponent 129");
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1.0f); err("negative attenuation");
    glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0f); err("GL_LIGHT8");
    glLightf(GL_LIGHT0, 0x1300, 1.0f); err("glLightf(bad pname)");
    glMaterialf(GL_FRONT, GL_SHININESS, 200.0f); err("shininess 200");
    glMaterialf(0x1234, GL_SHININESS, 2.0f); err("glMaterialf(bad face)");
    glEnable(0xdead); err("glEnable(bad)");
    glDisable(0xdead); err("glDisable(bad)");
    glViewport(0, 0, -1, 5); err("negative viewport");
    glScissor(0, 0, 4, -5); err("negative scissor");
    glPointSize(0.0f); err("point size 0");
    glLineWidth(-1.0f); err("line width -1");
    glClear(0x1); err("glClear(bad bit)");
    glDepthFunc(GL_LINE); err("glDepthFunc(bad)");
    glShadeModel(GL_LINE); err("glShadeModel(bad)");
    glCullFace(GL_CCW); err("glCullFace(bad)");
    glFrontFace(GL_FRONT); err("glFrontFace(bad)");
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL + 1); err("glPolygonMode(bad)");
    glOrtho(1, 1, 0, 1, 0, 1); err("glOrtho(l == r)");
    glFrustum(-1, 1, -1, 1, 0, 10); err("glFrustum(near 0)");
    glDrawArrays(GL_TRIANGLES, 0, -1); err("glDrawArrays(count -1)");
    glDrawArrays(0x77, 0, 3); err("glDrawArrays(bad mode)");
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, (void *)0); err("glDrawElements(GL_FLOAT indices)");
    glVertexPointer(5, GL_FLOAT, 0, 0); err("glVertexPointer(size 5)");
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, 0); err("glVertexPointer(GL_UNSIGNED_BYTE)");
    glColorPointer(3, GL_FLOAT, -4, 0); err("glColorPointer(stride -4)");
    glEnableClientState(0x1234); err("glEnableClientState(bad)");
    glPixelStorei(GL_PACK_ALIGNMENT, 3); err("pack alignment 3");
    glPixelStorei(GL_PACK_ROW_LENGTH, -1); err("pack row length -1");
    glPixelStorei(0x1234, 1); err("glPixelStorei(bad)");
    glPopAttrib(); err("glPopAttrib on empty stack");
    for (i = 0; i < 16; i++) glPushAttrib(GL_ALL_ATTRIB_BITS);
    err("16 attribute pushes");
    glPushAttrib(GL_ALL_ATTRIB_BITS); err("17th attribute push");
    for (i = 0; i < 16; i++) glPopAttrib();
    glHint(GL_FOG_HINT, GL_FOG); err("glHint(bad mode)");
    glGetString(0x1234); err("glGetString(bad)");
    glEnable(0xdead); glViewport(0, 0, -1, -1);
    {
        GLenum first = glGetError();
        GLenum second = glGetError();
        printf("%-40s error 0x%04x then 0x%04x\n", "two errors: first kept", first, second);
    }
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT); err("color control GL_FLAT");
    glColorMaterial(GL_FRONT, GL_SHININESS); err("glColorMaterial(GL_SHININESS)");
    glReadPixels(0, 0, 1, 1, GL_RGBA, 0x1234, 0); err("glReadPixels(bad type)");
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, 0); err("glReadPixels(width -1)");
    glGetError();
}

static void state(void) {
    GLfloat m[16], pos[4] = {1, 2, 3, 1}, dir[3] = {0, 0, -1}, v[4];
    print_ints("GL_MAX_LIGHTS", GL_MAX_LIGHTS, 1);
    print_ints("GL_MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH, 1);
    print_ints("GL_MAX_PROJECTION_STACK_DEPTH", GL_MAX_PROJECTION_STACK_DEPTH, 1);
    print_ints("GL_MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH, 1);
    print_ints("GL_MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH, 1);
    print_ints("GL_VIEWPORT", GL_VIEWPORT, 4);
    print_ints("GL_SCISSOR_BOX", GL_SCISSOR_BOX, 4);
    print_floats("GL_DEPTH_RANGE", GL_DEPTH_RANGE, 2);
    print_ints("GL_RED_BITS etc", GL_RED_BITS, 1);
    print_ints("GL_DEPTH_BITS", GL_DEPTH_BITS, 1);
    print_ints("GL_STENCIL_BITS", GL_STENCIL_BITS, 1);
    print_ints("GL_MATRIX_MODE", GL_MATRIX_MODE, 1);
    print_ints("GL_SHADE_MODEL", GL_SHADE_MODEL, 1);
    print_ints("GL_FRONT_FACE", GL_FRONT_FACE, 1);
    print_ints("GL_CULL_FACE_MODE", GL_CULL_FACE_MODE, 1);
    print_ints("GL_POLYGON_MODE", GL_POLYGON_MODE, 2);
    print_ints("GL_DEPTH_FUNC", GL_DEPTH_FUNC, 1);
    print_floats("GL_CURRENT_NORMAL", GL_CURRENT_NORMAL, 3);
    print_floats("GL_CURRENT_TEXTURE_COORDS", GL_CURRENT_TEXTURE_COORDS, 4);
    print_floats("GL_LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, 4);
    print_ints("GL_LIGHT_MODEL_AMBIENT (int)", GL_LIGHT_MODEL_AMBIENT, 4);
    glColor4ub(255, 128, 0, 64);
    print_floats("GL_CURRENT_COLOR after glColor4ub", GL_CURRENT_COLOR, 4);
    glColor3s(16384, -1, 32767);
    print_floats("GL_CURRENT_COLOR after glColor3s", GL_CURRENT_COLOR, 4);
    glNormal3b(127, -128, 0);
    print_floats("GL_CURRENT_NORMAL after glNormal3b", GL_CURRENT_NORMAL, 3);
    glTexCoord2i(3, 4);
    print_floats("GL_CURRENT_TEXTURE_COORDS after glTexCoord2i", GL_CURRENT_TEXTURE_COORDS, 4);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glRotatef(30, 1, 2, 3);
    glScalef(2, 0.5f, 1);
    print_floats("GL_MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, 16);
    print_floats("GL_TRANSPOSE_MODELVIEW_MATRIX", GL_TRANSPOSE_MODELVIEW_MATRIX, 16);
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir);
    glGetLightfv(GL_LIGHT1, GL_POSITION, v);
    printf("%-40s %.9g %.9g %.9g %.9g\n", "light 1 eye position", v[0], v[1], v[2], v[3]);
    glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v);
    printf("%-40s %.9g %.9g %.9g\n", "light 1 spot direction", v[0], v[1], v[2]);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    printf("%-40s %.9g %.9g %.9g %.9g\n", "light 0 diffuse", v[0], v[1], v[2], v[3]);
    glGetLightfv(GL_LIGHT2, GL_SPECULAR, v);
    printf("%-40s %.9g %.9g %.9g %.9g\n", "light 2 specular", v[0], v[1], v[2], v[3]);
    glMaterialf(GL_BACK, GL_SHININESS, 17);
    glGetMaterialfv(GL_BACK, GL_SHININESS, v);
    printf("%-40s %.9g\n", "back shininess", v[0]);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    printf("%-40s %.9g %.9g %.9g %.9g\n", "front diffuse", v[0], v[1], v[2], v[3]);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.25f, 0.5f, 0.75f);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    printf("%-40s %.9g %.9g %.9g %.9g\n", "colour-material ambient", v[0], v[1], v[2], v[3]);
    glDisable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glPopAttrib();
    printf("%-40s %d %d\n", "lighting, depth test after pop", glIsEnabled(GL_LIGHTING), glIsEnabled(GL_DEPTH_TEST));
    glPushAttrib(GL_LIGHTING_BIT | GL_POLYGON_BIT);
    glShadeModel(GL_FLAT);
    glCullFace(GL_FRONT);
    glPopAttrib();
    print_ints("shade model, cull face after pop", GL_SHADE_MODEL, 1);
    print_ints("GL_CULL_FACE_MODE after pop", GL_CULL_FACE_MODE, 1);
    glDisable(GL_LIGHTING);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    glLoadIdentity();
    glEnableClientState(GL_NORMAL_ARRAY);
    printf("%-40s %d %d\n", "normal array, vertex array enabled", glIsEnabled(GL_NORMAL_ARRAY), glIsEnabled(GL_VERTEX_ARRAY));
    glDisableClientState(GL_NORMAL_ARRAY);
    printf("%-40s %s\n", "GL_VERSION begins with a digit", (glGetString(GL_VERSION)[0] >= '1') ? "yes" : "no");
}

static void draw(void) {
    static const GLshort quad_xy[] = {4, 4, 28, 6, 26, 20, 6, 22};
    static const GLubyte quad_rgb[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0};
    static const GLfloat tri_interleaved[] = {
        /* C3F_V3F */
        1, 1, 0, 34, 4, 0, 0, 1, 1, 60, 6, 0, 1, 0, 1, 50, 22, 0,
    };
    static const GLubyte idx[] = {0, 1, 2, 0, 2, 3};
    int i;
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_SHORT, 0, quad_xy);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, quad_rgb);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx);
    glDisableClientState(GL_COLOR_ARRAY);
    glInterleavedArrays(GL_C3F_V3F, 0, tri_interleaved);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glColor3f(1, 1, 0);
    glRecti(40, 30, 60, 44);
    glColor3ub(200, 100, 50);
    glRectf(2.5f, 30.5f, 20.25f, 44.75f);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 5; i++) { glColor3f(i / 5.0f, 1, 0.5f); glVertex2f(24 + 6 * (i % 3), 26 + 3.3f * i); }
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    glColor3f(1, 0, 1); glVertex2i(10, 26); glVertex3d(52.5, 26.5, 0); glVertex4f(60, 2, 0, 1);
    glEnd();
    glVertexPointer(2, GL_SHORT, 0, quad_xy);
    glEnableClientState(GL_VERTEX_ARRAY);
    glColor3f(0, 1, 1);
    glBegin(GL_LINE_STRIP);
    glArrayElement(0); glArrayElement(2); glArrayElement(1);
    glEnd();
    glDisableClientState(GL_VERTEX_ARRAY);
    glFinish();
}

static void read_back(void) {
    static unsigned char buf[W * H * 16 + 4096];
    static float fbuf[W * H * 4];
    memset(buf, 0xcd, sizeof buf);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    printf("%-40s %08lx\n", "RGBA/UNSIGNED_BYTE", checksum(buf, W * H * 4));
    memset(buf, 0xcd, sizeof buf);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(3, 5, 13, 9, GL_RGB, GL_UNSIGNED_BYTE, buf);
    printf("%-40s %08lx\n", "RGB 13x9, alignment 4", checksum(buf, 16 * 9 * 3 + 64));
    memset(buf, 0xcd, sizeof buf);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 20);
    glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
    glReadPixels(10, 7, 11, 6, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    printf("%-40s %08lx\n", "RGBA with row length 20, skips 2/3", checksum(buf, 20 * 4 * 9));
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, fbuf);
    printf("%-40s %08lx\n", "RGBA/FLOAT", checksum((unsigned char *)fbuf, sizeof fbuf));
    glReadPixels(0, 0, W, H, GL_RGB, GL_FLOAT, fbuf);
    printf("%-40s %08lx\n", "RGB/FLOAT", checksum((unsigned char *)fbuf, W * H * 3 * 4));
    err("after reads");
}

/* glPixelTransfer applies to glReadPixels too: colour scales, biases and
 * maps (then a clamp unless floats are read), depth scale and bias, stencil
 * shift, offset and map. */
static void read_transfer(void) {
    static unsigned char buf[W * H * 4];
    static float fbuf[W * H * 4];
    static const GLfloat ramp[4] = {0.0f, 0.2f, 0.7f, 1.0f}, flip[2] = {1.0f, 0.0f}, half[3] = {0.5f, 0.5f, 0.25f};
    static const GLuint smap[4] = {3, 2, 1, 0};
    float px[4];
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 20, 20);
    glClearStencil(6);
    glClearDepth(0.3);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glScissor(20, 0, 20, 20);
    glClearStencil(201);
    glClearDepth(0.9);
    glClearColor(0.9f, 0.1f, 0.5f, 0.3f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glClearStencil(0);
    glClearDepth(1.0);
    glClearColor(0, 0, 0, 0);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glPixelTransferf(GL_BLUE_SCALE, 2.0f);
    glPixelTransferf(GL_ALPHA_BIAS, -0.5f);
    glReadPixels(5, 5, 1, 1, GL_RGBA, GL_FLOAT, px);
    printf("%-40s %.6f %.6f %.6f %.6f\n", "scaled and biased, float", px[0], px[1], px[2], px[3]);
    glReadPixels(25, 5, 1, 1, GL_RGBA, GL_FLOAT, px);
    printf("%-40s %.6f %.6f %.6f %.6f\n", "scaled and biased, float (2)", px[0], px[1], px[2], px[3]);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    printf("%-40s %08lx\n", "scaled and biased, RGBA bytes", checksum(buf, W * H * 4));
    glReadPixels(0, 0, W, H, GL_BGRA, GL_UNSIGNED_BYTE, buf);
    printf("%-40s %08lx\n", "scaled and biased, BGRA bytes", checksum(buf, W * H * 4));
    glReadPixels(0, 0, W, H, GL_LUMINANCE_ALPHA, GL_FLOAT, fbuf);
    printf("%-40s %08lx\n", "scaled and biased, LA floats", checksum((unsigned char *)fbuf, W * H * 8));
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, ramp);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, flip);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 3, half);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glReadPixels(5, 5, 1, 1, GL_RGBA, GL_FLOAT, px);
    printf("%-40s %.6f %.6f %.6f %.6f\n", "mapped, float", px[0], px[1], px[2], px[3]);
    glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, buf);
    printf("%-40s %08lx\n", "mapped, RGB bytes", checksum(buf, W * H * 3));
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.6f);
    glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, px);
    glReadPixels(25, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, px + 1);
    printf("%-40s %.6f %.6f\n", "depth scaled and biased", px[0], px[1]);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, buf);
    printf("%-40s %08lx\n", "depth scaled and biased, shorts", checksum(buf, W * H * 2));
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glPixelTransferi(GL_INDEX_SHIFT, 2);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, buf);
    printf("%-40s %d %d %08lx\n", "stencil shifted and offset", buf[5 * W + 5], buf[5 * W + 25], checksum(buf, W * H));
    glPixelTransferi(GL_INDEX_SHIFT, -1);
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, smap);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_INT, fbuf);
    printf("%-40s %08lx\n", "stencil shifted and mapped, uints", checksum((unsigned char *)fbuf, W * H * 4));
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    err("after reads with transfer");
}

/* Pixel buffer objects that are mapped, or too short for what a command
 * reads or writes: GL_INVALID_OPERATION (GL 1.5 §2.9, ARB_pixel_buffer_object). */
static void pbo_errors(void) {
    GLuint b[2];
    GLubyte stipple[128];
    glGenBuffers(2, b);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, b[0]);
    glBufferData(GL_PIXEL_PACK_BUFFER, 4096, NULL, GL_STREAM_READ);
    glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_READ_ONLY);
    err("map pack buffer");
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0);
    err("glReadPixels into mapped pack buffer");
    glGetPolygonStipple(0);
    err("glGetPolygonStipple into mapped pack");
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, 0);
    err("glReadPixels past pack buffer end");
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0);
    err("glReadPixels into pack buffer");
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b[1]);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, 16, NULL, GL_STREAM_DRAW);
    glRasterPos2i(0, 0);
    glBitmap(64, 64, 0, 0, 5, 0, 0);
    err("glBitmap past unpack buffer end");
    glPolygonStipple(0);
    err("glPolygonStipple past unpack buffer end");
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 0);
    err("glDrawPixels past unpack buffer end");
    glMapBuffer(GL_PIXEL_UNPACK_BUFFER, GL_WRITE_ONLY);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, 0);
    err("glDrawPixels from mapped unpack buffer");
    glBitmap(8, 8, 0, 0, 5, 0, 0);
    err("glBitmap from mapped unpack buffer");
    glPolygonStipple(0);
    err("glPolygonStipple from mapped unpack");
    glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER);
    glBitmap(8, 1, 0, 0, 5, 0, 0);
    err("glBitmap from unpack buffer");
    print_floats("raster position after the bitmaps", GL_CURRENT_RASTER_POSITION, 2);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glGetPolygonStipple(stipple);
    printf("%-40s %08lx\n", "polygon stipple", checksum(stipple, sizeof stipple));
    glDeleteBuffers(2, b);
    err("after pixel buffer errors");
}

/* Textures, pixel rectangles and buffer objects: errors, queries, pixels. */
static void textures_pixels_buffers(void) {
    static GLubyte tex[8 * 8 * 4], buf[W * H * 4];
    static const GLfloat quad[] = {2, 2, 0, 0, 40, 4, 1, 0, 38, 30, 1, 1, 4, 28, 0, 1};
    static const GLubyte letter[] = {0xc0, 0x00, 0xff, 0x00, 0xc0, 0x00, 0xff, 0xc0};
    GLuint names[3], vbo, ibo;
    GLint v[4];
    GLfloat f[4];
    static const GLubyte idx[] = {0, 1, 2, 0, 2, 3};
    int i;
    for (i = 0; i < 8 * 8 * 4; i++) tex[i] = (GLubyte) (i * 37 + (i >> 5) * 11);
    glGenTextures(3, names);
    printf("%-40s %u %u %u\n", "glGenTextures", names[0], names[1], names[2]);
    printf("%-40s %d\n", "glIsTexture before bind", glIsTexture(names[0]));
    glBindTexture(GL_TEXTURE_2D, names[0]);
    printf("%-40s %d\n", "glIsTexture after bind", glIsTexture(names[0]));
    glBindTexture(GL_TEXTURE_1D, names[0]); err("bind a 2D texture as 1D");
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex); err("glTexImage2D level -1");
    glTexImage2D(GL_TEXTURE_2D, 0, 7, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex); err("glTexImage2D internal format 7");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, tex); err("glTexImage2D border 2");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, tex); err("glTexImage2D RGB with 4444");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex); err("glTexImage2D 8x8");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 6, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, tex); err("glTexSubImage2D out of the image");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    err("glTexParameteri mag filter invalid");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, 3); err("glTexEnvi GL_RGB_SCALE 3");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, v);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, v + 1);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, v + 2);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, v + 3);
    printf("%-40s %d 0x%x 0x%x 0x%x\n", "width, format, min filter, env mode", v[0], v[1], v[2], v[3]);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, v);
    printf("%-40s %d\n", "proxy width of a too-large image", v[0]);
    err("after the texture state");
    glActiveTexture(GL_TEXTURE0 - 1); err("glActiveTexture(GL_TEXTURE0 - 1)");
    print_ints("GL_TEXTURE_BINDING_2D", GL_TEXTURE_BINDING_2D, 1);

    /* A textured quad from a vertex buffer, indices from an element buffer. */
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ibo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_RGBA); err("glBufferData usage GL_RGBA");
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, v);
    printf("%-40s %d\n", "GL_BUFFER_SIZE", v[0]);
    glVertexPointer(2, GL_FLOAT, 16, (const void *) 0);
    glTexCoordPointer(2, GL_FLOAT, 16, (const void *) 8);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glColor3f(0.5f, 0.8f, 1.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, (const void *) 0);
    glDisable(GL_TEXTURE_2D);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &vbo);
    printf("%-40s %d\n", "glIsBuffer after delete", glIsBuffer(vbo));

    /* The raster position, a bitmap, pixels drawn and copied. */
    glColor3f(1, 0.5f, 0.25f);
    glRasterPos2i(44, 30);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
    printf("%-40s %g %g %g %g\n", "GL_CURRENT_RASTER_POSITION", f[0], f[1], f[2], f[3]);
    glBitmap(10, 4, 0, 0, 12, 1, letter);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
    printf("%-40s %g %g\n", "raster position after glBitmap", f[0], f[1]);
    glRasterPos2i(-5, 10);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, v);
    printf("%-40s %d\n", "raster position valid outside", v[0]);
    glRasterPos2i(48, 6);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glDrawPixels(8, 8, GL_RGBA, GL_BITMAP, tex); err("glDrawPixels RGBA as bitmap");
    glDrawPixels(-1, 8, GL_RGBA, GL_UNSIGNED_BYTE, tex); err("glDrawPixels width -1");
    glRasterPos2i(54, 36);
    glCopyPixels(2, 2, 8, 8, GL_COLOR);
    glCopyPixels(2, 2, 8, 8, GL_RGBA); err("glCopyPixels type GL_RGBA");
    err("after the pixel rectangles");
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    printf("%-40s %08lx\n", "texture, buffers, pixels: RGBA", checksum(buf, W * H * 4));
    glReadPixels(0, 0, W, H, GL_LUMINANCE, GL_UNSIGNED_BYTE, buf);
    printf("%-40s %08lx\n", "LUMINANCE/UNSIGNED_BYTE", checksum(buf, W * H));
    glReadPixels(0, 0, W, H, GL_BGRA, GL_UNSIGNED_SHORT, buf);
    printf("%-40s %08lx\n", "BGRA/UNSIGNED_SHORT", checksum(buf, W * H * 8));
    glReadPixels(0, 0, W / 2, H / 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, buf);
    printf("%-40s %08lx\n", "RGB/UNSIGNED_SHORT_5_6_5", checksum(buf, W * H / 2));
    glReadPixels(0, 0, W / 2, H / 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, buf);
    printf("%-40s %08lx\n", "STENCIL_INDEX/UNSIGNED_BYTE", checksum(buf, W * H / 4));
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, buf); err("glReadPixels RGBA as 565");
}

/* Display lists: names, errors, queries while compiling, glCallLists types. */
static void lists(void) {
    GLuint base = glGenLists(3);
    printf("%-40s %u %d %d\n", "glGenLists(3), IsList base/base+3", base, glIsList(base), glIsList(base + 3));
    glGenLists(-1);
    err("glGenLists(-1)");
    printf("%-40s %u\n", "glGenLists(0)", glGenLists(0));
    glNewList(0, GL_COMPILE);
    err("glNewList(0)");
    glNewList(base, GL_RENDER);
    err("glNewList(bad mode)");
    glEndList();
    err("glEndList without glNewList");
    glNewList(base, GL_COMPILE);
    print_ints("GL_LIST_INDEX while compiling", GL_LIST_INDEX, 1);
    print_ints("GL_LIST_MODE while compiling", GL_LIST_MODE, 1);
    glNewList(base + 1, GL_COMPILE);
    err("nested glNewList");
    glColor3f(0.25f, 0.5f, 0.75f);
    glTranslatef(1, 2, 3);
    glViewport(0, 0, -1, 1); /* compiled: the error comes when it runs */
    glEndList();
    err("compiled bad glViewport");
    print_floats("current colour not changed by GL_COMPILE", GL_CURRENT_COLOR, 4);
    print_ints("GL_LIST_INDEX / MODE after", GL_LIST_INDEX, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glCallList(base);
    err("glCallList: the compiled error");
    print_floats("colour after glCallList", GL_CURRENT_COLOR, 4);
    print_floats("modelview after glCallList", GL_MODELVIEW_MATRIX, 16);
    glCallList(0);
    err("glCallList(0)");
    glCallList(9999);
    err("glCallList(unknown)");
    glNewList(base + 1, GL_COMPILE_AND_EXECUTE);
    glTranslatef(10, 0, 0);
    glEndList();
    print_floats("modelview after COMPILE_AND_EXECUTE", GL_MODELVIEW_MATRIX, 16);
    glLoadIdentity();
    glListBase(base);
    print_ints("GL_LIST_BASE", GL_LIST_BASE, 1);
    GLubyte ub[2] = {0, 1};
    glCallLists(2, GL_UNSIGNED_BYTE, ub);
    print_floats("modelview after glCallLists(ubyte)", GL_MODELVIEW_MATRIX, 16);
    err("glCallLists ran the bad glViewport");
    glLoadIdentity();
    GLubyte two[2] = {0, 1}; /* GL_2_BYTES: 0*256 + 1 */
    glCallLists(1, GL_2_BYTES, two);
    GLfloat fl[1] = {1.9f};
    glCallLists(1, GL_FLOAT, fl);
    print_floats("modelview after 2_BYTES and FLOAT", GL_MODELVIEW_MATRIX, 16);
    glCallLists(1, GL_DOUBLE, fl);
    err("glCallLists(GL_DOUBLE)");
    glCallLists(-1, GL_UNSIGNED_BYTE, ub);
    err("glCallLists(-1)");
    glPushAttrib(GL_LIST_BIT);
    glListBase(77);
    glPopAttrib();
    print_ints("GL_LIST_BASE after push/pop LIST_BIT", GL_LIST_BASE, 1);
    glListBase(0);
    glDeleteLists(base, -1);
    err("glDeleteLists(-1)");
    glDeleteLists(base, 3);
    printf("%-40s %d %d\n", "IsList after delete", glIsList(base), glIsList(base + 1));
    print_ints("GL_MAX_LIST_NESTING", GL_MAX_LIST_NESTING, 1);
    /* A list that calls itself stops at the nesting limit. */
    glNewList(5, GL_COMPILE);
    glTranslatef(0, 0, 1);
    glCallList(5);
    glEndList();
    glLoadIdentity();
    glCallList(5);
    print_floats("self-calling list (translate per level)", GL_MODELVIEW_MATRIX, 16);
    glBegin(GL_TRIANGLES);
    glNewList(6, GL_COMPILE);
    glEnd();
    err("glNewList inside glBegin");
    glLoadIdentity();
    /* A bad enum in a compiled command is an error now (COMPILE_AND_EXECUTE) and each time it runs. */
    glNewList(7, GL_COMPILE_AND_EXECUTE);
    glBegin(10000);
    glEnd();
    glEndList();
    err("compiled glBegin(bad) while compiling");
    glCallList(7);
    err("compiled glBegin(bad) when called");
    glNewList(8, GL_COMPILE);
    glShadeModel(GL_TRIANGLES);
    glEndList();
    err("compiled glShadeModel(bad), GL_COMPILE");
    glCallList(8);
    err("compiled glShadeModel(bad) when called");
    /* A compiled array draw run inside glBegin is refused whole. */
    glNewList(9, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 4); /* arrays disabled: still compiled */
    glEndList();
    glBegin(GL_QUADS);
    glCallList(9);
    glEnd();
    err("compiled glDrawArrays inside glBegin");
    glDeleteLists(5, 5);
    /* glEnable takes client arrays too (compatibility). */
    glEnable(GL_NORMAL_ARRAY);
    printf("%-40s %d\n", "glEnable(GL_NORMAL_ARRAY) enables it", glIsEnabled(GL_NORMAL_ARRAY));
    glDisable(GL_NORMAL_ARRAY);
    err("glEnable/glDisable(GL_NORMAL_ARRAY)");
    /* glMaterial leaves what colour material tracks alone. */
    GLfloat red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1};
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4fv(green);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, red);
    print_floats("tracked diffuse after glMaterial(red)", GL_CURRENT_COLOR, 4);
    GLfloat m[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    printf("%-40s %g %g %g %g\n", "diffuse (tracked)", m[0], m[1], m[2], m[3]);
    glGetMaterialfv(GL_BACK, GL_AMBIENT, m);
    printf("%-40s %g %g %g %g\n", "ambient (not tracked)", m[0], m[1], m[2], m[3]);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(1, 1, 1, 1);
}

/* Fragment operations: state, queries, errors, attribute groups. */
static void fragment_ops(void) {
    glAlphaFunc(GL_GEQUAL, 1.7f);
    print_floats("GL_ALPHA_TEST_REF (clamped)", GL_ALPHA_TEST_REF, 1);
    print_ints("GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC, 1);
    glAlphaFunc(GL_ONE, 0.5f);
    err("glAlphaFunc(bad)");
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE_MINUS_DST_COLOR);
    print_ints("GL_BLEND_SRC, GL_BLEND_DST", GL_BLEND_SRC, 1);
    print_ints("GL_BLEND_DST", GL_BLEND_DST, 1);
    glBlendFunc(GL_NEVER, GL_ONE);
    err("glBlendFunc(bad)");
    glStencilFunc(GL_LEQUAL, 300, 0x0f);
    print_ints("GL_STENCIL_REF (clamped to 8 bits)", GL_STENCIL_REF, 1);
    print_ints("GL_STENCIL_VALUE_MASK", GL_STENCIL_VALUE_MASK, 1);
    glStencilFunc(GL_LEQUAL, -4, 0xff);
    print_ints("GL_STENCIL_REF (negative)", GL_STENCIL_REF, 1);
    glStencilOp(GL_INCR, GL_INVERT, GL_REPLACE);
    print_ints("GL_STENCIL_FAIL", GL_STENCIL_FAIL, 1);
    print_ints("GL_STENCIL_PASS_DEPTH_FAIL", GL_STENCIL_PASS_DEPTH_FAIL, 1);
    print_ints("GL_STENCIL_PASS_DEPTH_PASS", GL_STENCIL_PASS_DEPTH_PASS, 1);
    glStencilOp(GL_KEEP, GL_ADD, GL_KEEP);
    err("glStencilOp(bad)");
    glStencilMask(0x3c);
    print_ints("GL_STENCIL_WRITEMASK", GL_STENCIL_WRITEMASK, 1);
    glLogicOp(GL_NAND);
    print_ints("GL_LOGIC_OP_MODE", GL_LOGIC_OP_MODE, 1);
    glLogicOp(GL_ADD);
    err("glLogicOp(bad)");
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_BLEND);
    glEnable(GL_ALPHA_TEST);
    glEnable(GL_STENCIL_TEST);
    glEnable(GL_COLOR_LOGIC_OP);
    glBlendFunc(GL_ONE, GL_ONE);
    glStencilMask(0xff);
    printf("%-40s %d %d %d %d\n", "enabled blend alpha stencil logic", glIsEnabled(GL_BLEND), glIsEnabled(GL_ALPHA_TEST),
           glIsEnabled(GL_STENCIL_TEST), glIsEnabled(GL_COLOR_LOGIC_OP));
    glPopAttrib();
    printf("%-40s %d %d %d %d\n", "after glPopAttrib", glIsEnabled(GL_BLEND), glIsEnabled(GL_ALPHA_TEST),
           glIsEnabled(GL_STENCIL_TEST), glIsEnabled(GL_COLOR_LOGIC_OP));
    print_ints("GL_BLEND_SRC restored", GL_BLEND_SRC, 1);
    print_ints("GL_STENCIL_WRITEMASK restored", GL_STENCIL_WRITEMASK, 1);
    glStencilMask(0xff);
    glStencilFunc(GL_ALWAYS, 0, 0xffffffff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glAlphaFunc(GL_ALWAYS, 0);
    glBlendFunc(GL_ONE, GL_ZERO);
    glLogicOp(GL_COPY);
    glPolygonOffset(1.5f, -2.0f);
    print_floats("GL_POLYGON_OFFSET_FACTOR", GL_POLYGON_OFFSET_FACTOR, 1);
    print_floats("GL_POLYGON_OFFSET_UNITS", GL_POLYGON_OFFSET_UNITS, 1);
    glEnable(GL_POLYGON_OFFSET_LINE);
    printf("%-40s %d %d %d\n", "offset fill line point enabled", glIsEnabled(GL_POLYGON_OFFSET_FILL),
           glIsEnabled(GL_POLYGON_OFFSET_LINE), glIsEnabled(GL_POLYGON_OFFSET_POINT));
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(0, 0);
    /* Clip planes are stored in eye space by the modelview in force. */
    GLdouble eq[4] = {1, 2, 3, 4}, back[4] = {0, 0, 0, 0};
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(1, 2, 3);
    glScalef(2, 2, 2);
    glClipPlane(GL_CLIP_PLANE3, eq);
    glPopMatrix();
    glGetClipPlane(GL_CLIP_PLANE3, back);
    printf("%-40s %.9g %.9g %.9g %.9g\n", "glGetClipPlane (eye space)", back[0], back[1], back[2], back[3]);
    glClipPlane(GL_CLIP_PLANE0 + 6, eq);
    err("glClipPlane(GL_CLIP_PLANE6)");
    glEnable(GL_CLIP_PLANE3);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_CLIP_PLANE3);
    glPopAttrib();
    printf("%-40s %d\n", "GL_CLIP_PLANE3 after push/pop enable", glIsEnabled(GL_CLIP_PLANE3));
    glDisable(GL_CLIP_PLANE3);
    GLubyte idx[3] = {0, 1, 2};
    glDrawRangeElements(GL_TRIANGLES, 5, 2, 3, GL_UNSIGNED_BYTE, idx);
    err("glDrawRangeElements(end < start)");
    glDrawRangeElements(GL_TRIANGLES, 0, 2, -1, GL_UNSIGNED_BYTE, idx);
    err("glDrawRangeElements(count < 0)");
    err("after fragment ops");
}

/* GL 1.2-1.4 additions and extensions: selection hit records, blending and
 * stipple state, 3D textures, framebuffer objects. */
static void selection_and_objects(void) {
    GLuint hits[32];
    memset(hits, 0xee, sizeof hits);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRenderMode(GL_SELECT);
    err("glRenderMode(GL_SELECT) without a buffer");
    glRenderMode(GL_RENDER);
    glSelectBuffer(32, hits);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(7);
    glBegin(GL_TRIANGLES); /* inside: a hit at z 0.25 .. 0.75 */
    glVertex3f(5, 5, 0.5f); glVertex3f(20, 5, -0.5f); glVertex3f(5, 20, 0.0f);
    glEnd();
    glLoadName(8);
    glBegin(GL_TRIANGLES); /* outside the volume: no hit */
    glVertex3f(500, 5, 0); glVertex3f(520, 5, 0); glVertex3f(500, 20, 0);
    glEnd();
    glPushName(9);
    glRasterPos3f(10, 10, 0.2f); /* a valid raster position is a hit */
    glPopName();
    glPopName();
    glPopName();
    err("glPopName on an empty name stack");
    glLoadName(3);
    err("glLoadName on an empty name stack");
    print_ints("GL_NAME_STACK_DEPTH", GL_NAME_STACK_DEPTH, 1);
    GLint n = glRenderMode(GL_RENDER);
    printf("%-40s %d\n", "selection hits", n);
    for (int i = 0; i < 12; i++) printf("%-40s %d %08x\n", "hit record value", i, hits[i]);
    glRenderMode(0x1234);
    err("glRenderMode(bad mode)");

    /* Feedback: a triangle, one crossing the near plane (clipped), a line
     * strip, points, a pass-through marker and a bitmap's raster position. */
    GLfloat fbuf[256];
    memset(fbuf, 0, sizeof fbuf);
    glFeedbackBuffer(256, GL_3D_COLOR_TEXTURE, fbuf);
    glRenderMode(GL_FEEDBACK);
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
    glTexCoord4f(1, 2, 3, 4);
    glBegin(GL_TRIANGLES);
    glVertex3f(5, 5, 0.5f); glVertex3f(20, 5, -0.5f); glVertex3f(5, 20, 0.0f);
    glColor3f(1, 0, 0);
    glVertex3f(30, 5, 0.5f); glVertex3f(40, 5, 3.0f); glVertex3f(30, 20, 0.5f);
    glEnd();
    glPassThrough(42.0f);
    glBegin(GL_LINE_STRIP);
    glVertex2f(1, 1); glVertex2f(10, 3); glVertex2f(12, 9);
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(3, 4);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_QUADS);
    glVertex2f(2, 2); glVertex2f(9, 2); glVertex2f(9, 9); glVertex2f(2, 9);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glRasterPos2f(8, 9);
    glBitmap(0, 0, 0, 0, 1, 1, NULL);
    GLint fcount = glRenderMode(GL_RENDER);
    printf("%-40s %d\n", "feedback values", fcount);
    for (int i = 0; i < fcount && i < 256; i++) printf("%-40s %d %.4f\n", "feedback value", i, fbuf[i]);
    glFeedbackBuffer(4, GL_2D, fbuf);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glVertex2f(5, 5); glVertex2f(20, 5); glVertex2f(5, 20);
    glEnd();
    printf("%-40s %d\n", "feedback overflow", glRenderMode(GL_RENDER));
    glFeedbackBuffer(4, 0x1234, fbuf);
    err("glFeedbackBuffer(bad type)");

    /* Evaluators, seen through feedback: a cubic curve with colours, a
     * bicubic patch with GL_AUTO_NORMAL under lighting, a rational patch. */
    static const GLfloat curve[4][3] = {{2, 2, 0}, {10, 30, 0.2f}, {30, 2, -0.4f}, {40, 25, 0.1f}};
    static const GLfloat curve_colors[2][4] = {{1, 0, 0, 1}, {0, 0.5f, 1, 0.5f}};
    GLfloat patch[4][4][3];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            patch[i][j][0] = 5.0f + 10.0f * (GLfloat)i;
            patch[i][j][1] = 5.0f + 9.0f * (GLfloat)j;
            patch[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 0.6f : -0.2f * (GLfloat)(i + j) / 6.0f;
        }
    GLfloat rational[2][2][4] = {{{4, 4, 0, 1}, {8, 40, 0, 2}}, {{40, 6, 0, 1}, {30, 30, 0.5f, 0.5f}}};
    /* The current colour is set in full first: after the glColor3f above,
     * Mesa's vbo keeps the colour's stale fourth component (0.4) across an
     * evaluation's save and restore of the current vertex, where GL has
     * alpha 1 (gerel's); that Mesa quirk is not what this compares. */
    glColor4f(1, 0, 0, 1);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &curve_colors[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(5, 0.0f, 1.0f);
    glFeedbackBuffer(256, GL_3D_COLOR, fbuf);
    glRenderMode(GL_FEEDBACK);
    glEvalMesh1(GL_LINE, 0, 5);
    glEvalCoord1f(0.3f);
    GLint ecount = glRenderMode(GL_RENDER);
    printf("%-40s %d\n", "evaluated curve values", ecount);
    for (int i = 0; i < ecount && i < 256; i++) printf("%-40s %d %.5f\n", "curve value", i, fbuf[i]);
    glDisable(GL_MAP1_VERTEX_3);
    glDisable(GL_MAP1_COLOR_4);
    GLfloat cur[4];
    glGetFloatv(GL_CURRENT_COLOR, cur);
    printf("%-40s %.3f %.3f %.3f %.3f\n", "current colour after evaluation", cur[0], cur[1], cur[2], cur[3]);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMapGrid2f(3, 0.0f, 1.0f, 2, 0.0f, 1.0f);
    glFeedbackBuffer(256, GL_3D_COLOR, fbuf);
    glRenderMode(GL_FEEDBACK);
    glEvalMesh2(GL_FILL, 0, 3, 0, 2);
    ecount = glRenderMode(GL_RENDER);
    printf("%-40s %d\n", "evaluated patch values", ecount);
    for (int i = 0; i < ecount && i < 256; i++) printf("%-40s %d %.5f\n", "patch value", i, fbuf[i]);
    glDisable(GL_LIGHTING);
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 8, 2, 0, 1, 4, 2, &rational[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glFeedbackBuffer(256, GL_4D_COLOR_TEXTURE, fbuf);
    glRenderMode(GL_FEEDBACK);
    glEvalMesh2(GL_POINT, 0, 2, 0, 1);
    glEvalPoint2(1, 1);
    ecount = glRenderMode(GL_RENDER);
    printf("%-40s %d\n", "evaluated rational values", ecount);
    for (int i = 0; i < ecount && i < 256; i++) printf("%-40s %d %.5f\n", "rational value", i, fbuf[i]);
    glDisable(GL_MAP2_VERTEX_4);
    glDisable(GL_MAP2_VERTEX_3);
    glDisable(GL_AUTO_NORMAL);
    GLfloat got[16];
    glGetMapfv(GL_MAP2_VERTEX_4, GL_ORDER, got);
    printf("%-40s %.0f %.0f\n", "GL_MAP2_VERTEX_4 order", got[0], got[1]);
    glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF, got);
    printf("%-40s %.2f %.2f %.2f\n", "GL_MAP1_COLOR_4 coefficients", got[0], got[5], got[7]);
    glGetMapfv(GL_MAP1_NORMAL, GL_DOMAIN, got);
    printf("%-40s %.2f %.2f\n", "GL_MAP1_NORMAL domain", got[0], got[1]);
    glMap1f(GL_MAP1_VERTEX_3, 0, 0, 3, 4, &curve[0][0]);
    err("glMap1f(u1 == u2)");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 4, &curve[0][0]);
    err("glMap1f(stride < 3)");
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
    err("glMap1f(a surface target)");
    glEvalMesh2(GL_LINE_STRIP, 0, 1, 0, 1);
    err("glEvalMesh2(bad mode)");
    glMapGrid1f(0, 0, 1);
    err("glMapGrid1f(0 segments)");

    /* GL_EXT_packed_depth_stencil on the window's buffers. */
    glClearDepth(0.375);
    glClearStencil(0x5a);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    GLuint ds[8 * 4];
    glReadPixels(0, 0, 8, 4, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, ds);
    printf("%-40s %08x %08x\n", "depth-stencil words", ds[0], ds[31]);
    for (int i = 0; i < 32; i++) ds[i] = ((GLuint)(i * 400000) << 8) | (GLuint)i;
    glWindowPos2i(2, 3);
    glDisable(GL_DEPTH_TEST);
    glDrawPixels(8, 4, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, ds);
    err("glDrawPixels(GL_DEPTH_STENCIL)");
    glCopyPixels(2, 3, 4, 2, GL_DEPTH_STENCIL);
    err("glCopyPixels(GL_DEPTH_STENCIL)");
    glReadPixels(0, 0, 8, 4, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, ds);
    printf("%-40s %08lx\n", "depth-stencil after draw and copy", checksum((GLubyte *)ds, sizeof ds));
    glReadPixels(0, 0, 8, 4, GL_DEPTH_STENCIL, GL_FLOAT, ds);
    err("glReadPixels(GL_DEPTH_STENCIL, GL_FLOAT)");

    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
    glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
    glBlendColor(0.25f, 2.0f, -1.0f, 0.5f);
    print_ints("GL_BLEND_SRC_RGB", GL_BLEND_SRC_RGB, 1);
    print_ints("GL_BLEND_DST_ALPHA", GL_BLEND_DST_ALPHA, 1);
    print_ints("GL_BLEND_EQUATION_RGB", GL_BLEND_EQUATION, 1);
    print_ints("GL_BLEND_EQUATION_ALPHA", GL_BLEND_EQUATION_ALPHA, 1);
    print_floats("GL_BLEND_COLOR", GL_BLEND_COLOR, 4);
    glBlendEquation(GL_LOGIC_OP);
    err("glBlendEquation(GL_LOGIC_OP)");
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_SRC_ALPHA_SATURATE + 1);
    err("glBlendFuncSeparate(bad factor)");
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ZERO);
    glLineStipple(300, 0xf0f0);
    print_ints("GL_LINE_STIPPLE_REPEAT (clamped)", GL_LINE_STIPPLE_REPEAT, 1);
    print_ints("GL_LINE_STIPPLE_PATTERN", GL_LINE_STIPPLE_PATTERN, 1);
    GLubyte stipple[128], back[128];
    for (int i = 0; i < 128; i++) stipple[i] = (GLubyte)(i * 37);
    glPolygonStipple(stipple);
    glGetPolygonStipple(back);
    printf("%-40s %08lx\n", "glGetPolygonStipple", checksum(back, sizeof back));

    GLuint t3;
    glGenTextures(1, &t3);
    glBindTexture(GL_TEXTURE_3D, t3);
    GLubyte vol[4 * 4 * 2 * 4];
    for (size_t i = 0; i < sizeof vol; i++) vol[i] = (GLubyte)(i * 11);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
    err("glTexImage3D");
    GLint depth = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &depth);
    printf("%-40s %d\n", "GL_TEXTURE_DEPTH", depth);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, vol);
    err("glTexSubImage3D past the depth");
    glTexImage3D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
    err("glTexImage3D(GL_TEXTURE_2D)");
    GLubyte vol_back[sizeof vol];
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol_back);
    printf("%-40s %08lx\n", "glGetTexImage(GL_TEXTURE_3D)", checksum(vol_back, sizeof vol_back));
    glDeleteTextures(1, &t3);

    GLuint fb, rb[2], tex;
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    printf("%-40s %04x\n", "status with nothing attached", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glGenRenderbuffers(2, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 16, 8);
    GLint v = 0;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &v);
    printf("%-40s %d\n", "GL_RENDERBUFFER_WIDTH", v);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_RED_SIZE, &v);
    printf("%-40s %d\n", "GL_RENDERBUFFER_RED_SIZE", v);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, -1, 8);
    err("glRenderbufferStorage(width -1)");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT16, 16, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    printf("%-40s %04x\n", "status, colour and depth", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    printf("%-40s %04x\n", "colour attachment type", v);
    glViewport(0, 0, 16, 8);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 16, 0, 8, -1, 1);
    glColor3f(1, 0.5f, 0);
    glBegin(GL_TRIANGLES);
    glVertex3f(1, 1, 0.5f); glVertex3f(14, 2, 0.5f); glVertex3f(3, 7, 0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    GLubyte px[16 * 8 * 4];
    glReadPixels(0, 0, 16, 8, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("%-40s %08lx\n", "framebuffer object colour", checksum(px, sizeof px));
    GLushort z[16 * 8];
    glReadPixels(0, 0, 16, 8, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, z);
    printf("%-40s %08lx\n", "framebuffer object depth", checksum((GLubyte *)z, sizeof z));
    print_ints("GL_DEPTH_BITS of the object", GL_DEPTH_BITS, 1);
    glDrawBuffer(GL_BACK);
    err("glDrawBuffer(GL_BACK) on an object");
    /* Render to texture, then read the texture back through the window. */
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    glClearColor(0.9f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0); glVertex2f(16, 0); glVertex2f(0, 8);
    glEnd();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("%-40s %08lx\n", "rendered texture", checksum(px, sizeof px));
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    err("attaching to the window's framebuffer");
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    err("glDrawBuffer(GL_COLOR_ATTACHMENT0) on the window");
    glDeleteFramebuffers(1, &fb);
    glDeleteRenderbuffers(2, rb);
    glDeleteTextures(1, &tex);

    /* GL_ARB_framebuffer_object: images of different sizes, the depth-stencil
     * attachment point, attachment queries, multisample renderbuffers
     * resolved by a blit (a flat colour: colour per sample or per pixel
     * is then the same). */
    GLuint fb2[2], rb2[4];
    glGenFramebuffers(2, fb2);
    glGenRenderbuffers(4, rb2);
    glBindFramebuffer(GL_FRAMEBUFFER, fb2[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb2[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 16, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb2[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb2[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, 20, 10);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb2[1]);
    printf("%-40s %04x\n", "status, sizes differ", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    static const GLenum fbo_pnames[] = {
        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE,
        GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE,
        GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE,
        GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING,
    };
    static const GLenum fbo_points[] = {
        GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT, GL_STENCIL_ATTACHMENT, GL_DEPTH_STENCIL_ATTACHMENT,
    };
    for (unsigned p = 0; p < sizeof fbo_points / sizeof *fbo_points; p++) {
        for (unsigned q = 0; q < sizeof fbo_pnames / sizeof *fbo_pnames; q++) {
            v = -1;
            glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, fbo_points[p], fbo_pnames[q], &v);
            char label[64];
            snprintf(label, sizeof label, "attachment %04x pname %04x", fbo_points[p], fbo_pnames[q]);
            printf("%-40s %d (error %04x)\n", label, v, glGetError());
        }
    }
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &v);
    err("depth-stencil query of differing images");
    print_ints("GL_MAX_SAMPLES", GL_MAX_SAMPLES, 1);
    glBindRenderbuffer(GL_RENDERBUFFER, rb2[2]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 2, GL_RGBA8, 16, 8);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &v);
    printf("%-40s %d\n", "GL_RENDERBUFFER_SAMPLES asked 2", v);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 64, GL_RGBA8, 16, 8);
    /* Above GL_MAX_SAMPLES: GL_INVALID_VALUE by GL_ARB_framebuffer_object,
     * GL_INVALID_OPERATION by GL_ARB_internalformat_query (Mesa has it,
     * gerel does not): an error either way. */
    printf("%-40s %d\n", "glRenderbufferStorageMultisample(64) errs", glGetError() != GL_NO_ERROR);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 16, 8);
    glBindRenderbuffer(GL_RENDERBUFFER, rb2[3]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, 16, 8);
    glBindFramebuffer(GL_FRAMEBUFFER, fb2[1]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb2[2]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb2[1]);
    printf("%-40s %04x\n", "status, samples mixed", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb2[3]);
    printf("%-40s %04x\n", "status, multisample", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    print_ints("GL_SAMPLE_BUFFERS, GL_SAMPLES", GL_SAMPLE_BUFFERS, 1);
    print_ints("GL_SAMPLES of the object", GL_SAMPLES, 1);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glColor4f(0.3f, 0.6f, 0.9f, 0.7f);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.3f, 0.2f, 0.25f); glVertex3f(15.1f, 1.7f, -0.5f); glVertex3f(2.9f, 7.8f, 0.5f);
    glEnd();
    glColor4f(0.9f, 0.2f, 0.1f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex3f(8.3f, 0.1f, 0.0f); glVertex3f(12.2f, 7.9f, 0.0f); glVertex3f(1.4f, 5.3f, 0.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb2[0]);
    glBlitFramebuffer(0, 0, 16, 8, 0, 0, 16, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    err("resolving blit");
    glBlitFramebuffer(0, 0, 16, 8, 0, 0, 32, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    err("scaling blit from a multisample source");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fb2[0]);
    glReadPixels(0, 0, 16, 8, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("%-40s %08lx\n", "multisample resolve", checksum(px, sizeof px));
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    /* The window's own buffers, as GL_ARB_framebuffer_object lets them be asked. */
    static const GLenum window_points[] = { GL_FRONT_LEFT, GL_BACK_LEFT, GL_DEPTH, GL_STENCIL, GL_COLOR_ATTACHMENT0 };
    static const GLenum window_pnames[] = {
        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE,
        GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE,
        GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
    };
    for (unsigned p = 0; p < sizeof window_points / sizeof *window_points; p++) {
        for (unsigned q = 0; q < sizeof window_pnames / sizeof *window_pnames; q++) {
            v = -1;
            glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, window_points[p], window_pnames[q], &v);
            char label[64];
            snprintf(label, sizeof label, "window %04x pname %04x", window_points[p], window_pnames[q]);
            printf("%-40s %d (error %04x)\n", label, v, glGetError());
        }
    }
    /* GL_ARB_texture_rg: red and red-green images and pixel data. */
    static const GLubyte rg_texels[2 * 2 * 2] = { 10, 20, 30, 40, 50, 60, 70, 80 };
    GLuint rg_tex;
    glGenTextures(1, &rg_tex);
    glBindTexture(GL_TEXTURE_2D, rg_tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RG8, 2, 2, 0, GL_RG, GL_UNSIGNED_BYTE, rg_texels);
    err("glTexImage2D(GL_RG8)");
    GLint rg_sizes[4];
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &rg_sizes[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_GREEN_SIZE, &rg_sizes[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BLUE_SIZE, &rg_sizes[2]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &rg_sizes[3]);
    printf("%-40s %d %d %d %04x\n", "GL_RG8 sizes and format", rg_sizes[0], rg_sizes[1], rg_sizes[2], rg_sizes[3]);
    GLubyte rg_back[2 * 2 * 4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rg_back);
    printf("%-40s %08lx\n", "GL_RG8 read as RGBA", checksum(rg_back, sizeof rg_back));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RED, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, rg_back);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RG, GL_UNSIGNED_BYTE, rg_back);
    printf("%-40s %08lx\n", "GL_RED read as RG", checksum(rg_back, 2 * 2 * 2));
    glDeleteTextures(1, &rg_tex);
    glBindFramebuffer(GL_FRAMEBUFFER, fb2[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb2[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RG8, 16, 8);
    printf("%-40s %04x\n", "status, GL_RG8 colour", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rg_back);
    printf("%-40s %d %d %d %d\n", "GL_RG8 cleared, read as RGBA", rg_back[0], rg_back[1], rg_back[2], rg_back[3]);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fb2[0]);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rg_back);
    printf("%-40s %d %d %d %d\n", "window blitted into GL_RG8", rg_back[0], rg_back[1], rg_back[2], rg_back[3]);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glRasterPos2i(0, 0);
    glDrawPixels(2, 2, GL_RG, GL_UNSIGNED_BYTE, rg_texels);
    glReadPixels(0, 0, 2, 2, GL_RG, GL_UNSIGNED_BYTE, rg_back);
    printf("%-40s %08lx\n", "glDrawPixels(GL_RG) read as RG", checksum(rg_back, 2 * 2 * 2));
    glDrawPixels(2, 2, GL_RG, GL_UNSIGNED_SHORT_5_6_5, rg_texels);
    err("glDrawPixels(GL_RG, 5_6_5)");
    /* GL_ARB_depth_buffer_float: float depth-stencil pixel data with the
     * window's 24/8 buffer, 32-bit float depth textures and renderbuffers. */
    GLuint ds_pairs[4 * 2 * 2];
    static const float ds_depths[4] = { 0.0f, 0.25f, 0.6f, 1.5f };
    for (int k = 0; k < 4; k++) {
        memcpy(&ds_pairs[2 * k], &ds_depths[k], 4);
        ds_pairs[2 * k + 1] = 0xabcd00u | (GLuint)(17 * k + 3);
    }
    glWindowPos2i(3, 2);
    glDrawPixels(2, 2, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, ds_pairs);
    err("glDrawPixels(DEPTH_STENCIL, FLOAT_32_UNSIGNED_INT_24_8_REV)");
    GLuint ds_back[4 * 2];
    glReadPixels(3, 2, 2, 2, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, ds_back);
    for (int k = 0; k < 4; k++) {
        float z;
        memcpy(&z, &ds_back[2 * k], 4);
        printf("%-40s %.9g %u\n", "float depth-stencil read back", z, ds_back[2 * k + 1]);
    }
    glReadPixels(3, 2, 2, 2, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, ds_back);
    printf("%-40s %08x %08x\n", "the same as 24_8", ds_back[0], ds_back[3]);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, ds_back);
    err("glReadPixels(DEPTH_COMPONENT, FLOAT_32_UNSIGNED_INT_24_8_REV)");
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_INT_24_8, ds_back);
    err("glDrawPixels(RGBA, UNSIGNED_INT_24_8)");
    GLuint f32_tex;
    glGenTextures(1, &f32_tex);
    glBindTexture(GL_TEXTURE_2D, f32_tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH32F_STENCIL8, 2, 2, 0, GL_DEPTH_STENCIL,
                 GL_FLOAT_32_UNSIGNED_INT_24_8_REV, ds_pairs);
    err("glTexImage2D(GL_DEPTH32F_STENCIL8)");
    GLint f32_sizes[2];
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &f32_sizes[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, &f32_sizes[1]);
    printf("%-40s %d %d\n", "GL_DEPTH32F_STENCIL8 depth, stencil bits", f32_sizes[0], f32_sizes[1]);
    float f32_back[4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f32_back);
    printf("%-40s %.9g %.9g %.9g %.9g\n", "its depths", f32_back[0], f32_back[1], f32_back[2], f32_back[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, ds_depths);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f32_back);
    printf("%-40s %.9g %.9g %.9g %.9g\n", "GL_DEPTH_COMPONENT32F depths", f32_back[0], f32_back[1], f32_back[2], f32_back[3]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, ds_back);
    err("glGetTexImage(GL_DEPTH_STENCIL) of a depth-only image");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 2, 2, 0, GL_DEPTH_STENCIL,
                 GL_FLOAT_32_UNSIGNED_INT_24_8_REV, ds_pairs);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, ds_back);
    printf("%-40s %08x %08x %08x\n", "GL_DEPTH24_STENCIL8 as 24_8, depth", ds_back[0] >> 8, ds_back[1] >> 8, ds_back[2] >> 8);
    glDeleteTextures(1, &f32_tex);
    glBindRenderbuffer(GL_RENDERBUFFER, rb2[3]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH32F_STENCIL8, 4, 4);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_DEPTH_SIZE, &v);
    printf("%-40s %d\n", "GL_DEPTH32F_STENCIL8 renderbuffer depth", v);
    /* Luminance, luminance-alpha, intensity and alpha images drawn into
     * through a framebuffer object, read back from it and as textures. */
    static const GLenum drawn_formats[] = { GL_LUMINANCE8, GL_LUMINANCE8_ALPHA8, GL_INTENSITY8, GL_ALPHA8, GL_RGB8, GL_R8 };
    for (unsigned k = 0; k < sizeof drawn_formats / sizeof *drawn_formats; k++) {
        GLuint drawn_tex;
        glGenTextures(1, &drawn_tex);
        glBindTexture(GL_TEXTURE_2D, drawn_tex);
        glTexImage2D(GL_TEXTURE_2D, 0, drawn_formats[k], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glBindFramebuffer(GL_FRAMEBUFFER, fb2[0]);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, drawn_tex, 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
        GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        glClearColor(0.25f, 0.5f, 0.75f, 0.6f);
        glClear(GL_COLOR_BUFFER_BIT);
        GLubyte drawn[4] = { 0 }, as_texture[4] = { 0 };
        glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, drawn);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, as_texture);
        printf("drawn %04x: status %04x read %d %d %d %d texture %d %d %d %d\n", drawn_formats[k], status,
               drawn[0], drawn[1], drawn[2], drawn[3], as_texture[0], as_texture[1], as_texture[2], as_texture[3]);
        glDeleteTextures(1, &drawn_tex);
    }
    err("drawn formats");
    /* The accumulation buffer, with Mesa's 16-bit arithmetic. */
    print_ints("GL_ACCUM_RED_BITS", GL_ACCUM_RED_BITS, 1);
    glClearAccum(0.1f, -0.3f, 2.0f, 0.5f);
    print_floats("GL_ACCUM_CLEAR_VALUE", GL_ACCUM_CLEAR_VALUE, 4);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
    glAccum(GL_ACCUM, 0.5f);
    glColor4f(0.9f, 0.1f, 0.35f, 0.3f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRecti(2, 2, 9, 7);
    glAccum(GL_ACCUM, 0.25f);
    glAccum(GL_MULT, 1.7f);
    glAccum(GL_ADD, -0.05f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(4, 0, 20, 20);
    glAccum(GL_LOAD, 0.3f);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glAccum(GL_RETURN, 1.25f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    GLubyte accum_px[12 * 10 * 4];
    glReadPixels(0, 0, 12, 10, GL_RGBA, GL_UNSIGNED_BYTE, accum_px);
    printf("%-40s %08lx\n", "after glAccum", checksum(accum_px, sizeof accum_px));
    printf("%-40s %d %d %d %d\n", "one accumulated pixel", accum_px[(3 * 12 + 3) * 4], accum_px[(3 * 12 + 3) * 4 + 1],
           accum_px[(3 * 12 + 3) * 4 + 2], accum_px[(3 * 12 + 3) * 4 + 3]);
    glAccum(GL_RED, 1.0f);
    err("glAccum(GL_RED)");
    glBegin(GL_POINTS);
    glAccum(GL_LOAD, 1.0f);
    glEnd();
    err("glAccum inside glBegin");
    glBindFramebuffer(GL_FRAMEBUFFER, fb2[0]);
    glAccum(GL_LOAD, 1.0f);
    err("glAccum into a framebuffer object");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    /* GL_ARB_texture_rectangle: defaults and refusals. */
    GLuint rect_tex;
    glGenTextures(1, &rect_tex);
    glBindTexture(GL_TEXTURE_RECTANGLE, rect_tex);
    print_ints("GL_TEXTURE_BINDING_RECTANGLE", GL_TEXTURE_BINDING_RECTANGLE, 1);
    GLint rect_params[3];
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MIN_FILTER, &rect_params[0]);
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_S, &rect_params[1]);
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_T, &rect_params[2]);
    printf("%-40s %04x %04x %04x\n", "rectangle min filter, wraps", rect_params[0], rect_params[1], rect_params[2]);
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_WRAP_S, GL_REPEAT);
    err("rectangle GL_REPEAT");
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    err("rectangle mipmap filter");
    glTexParameteri(GL_TEXTURE_RECTANGLE, GL_TEXTURE_BASE_LEVEL, 1);
    err("rectangle base level 1");
    glTexImage2D(GL_TEXTURE_RECTANGLE, 1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    err("rectangle level 1");
    glTexImage2D(GL_TEXTURE_RECTANGLE, 0, GL_RGBA, 5, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    err("rectangle 5x3");
    glEnable(GL_TEXTURE_RECTANGLE);
    printf("%-40s %d\n", "GL_TEXTURE_RECTANGLE enabled", glIsEnabled(GL_TEXTURE_RECTANGLE));
    glDisable(GL_TEXTURE_RECTANGLE);
    glDeleteTextures(1, &rect_tex);
    /* Colour-index state an RGBA context keeps. */
    glIndexi(7);
    glBegin(GL_POINTS);
    glIndexf(3.5f);
    glEnd();
    print_floats("GL_CURRENT_INDEX", GL_CURRENT_INDEX, 1);
    glClearIndex(2.0f);
    glIndexMask(0xf0);
    print_floats("GL_INDEX_CLEAR_VALUE", GL_INDEX_CLEAR_VALUE, 1);
    print_ints("GL_INDEX_WRITEMASK", GL_INDEX_WRITEMASK, 1);
    glPushAttrib(GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
    glIndexi(9);
    glClearIndex(5.0f);
    glClearAccum(0, 0, 0, 0);
    glPopAttrib();
    print_floats("GL_CURRENT_INDEX after pop", GL_CURRENT_INDEX, 1);
    print_floats("GL_INDEX_CLEAR_VALUE after pop", GL_INDEX_CLEAR_VALUE, 1);
    print_floats("GL_ACCUM_CLEAR_VALUE after pop", GL_ACCUM_CLEAR_VALUE, 4);
    glIndexMask(~0u);
    err("colour-index state");
    /* glDrawArrays inside a glBegin compiled and executed: the error is
     * compiled too, and raised again when the list is called. */
    GLuint cae_list = glGenLists(1);
    glNewList(cae_list, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, 1);
    glEnd();
    glEndList();
    err("glDrawArrays in a compiled glBegin");
    glCallList(cae_list);
    err("calling that list");
    glDeleteLists(cae_list, 1);
    glDeleteFramebuffers(2, fb2);
    glDeleteRenderbuffers(4, rb2);
    glViewport(0, 0, W, H);
    err("after selection and objects");
}

/* GL 1.4's vertex attributes and point parameters: current values, array
 * state, push/pop, and the errors their misuse gives. */
static void gl14_attribs(void) {
    static const GLfloat fogs[4] = { 1, 2, 3, 4 };
    static const GLubyte colors[12] = { 0 };
    static const GLint firsts[2] = { 0, 0 };
    static const GLsizei counts[2] = { 3, -1 };
    void *p = NULL;
    glGetError();
    print_floats("initial secondary colour", GL_CURRENT_SECONDARY_COLOR, 4);
    print_floats("initial fog coordinate", GL_CURRENT_FOG_COORDINATE, 1);
    print_ints("initial fog coordinate source", GL_FOG_COORDINATE_SOURCE, 1);
    glSecondaryColor3ub(255, 128, 0);
    print_floats("secondary colour 3ub", GL_CURRENT_SECONDARY_COLOR, 4);
    print_ints("secondary colour as integers", GL_CURRENT_SECONDARY_COLOR, 4);
    glSecondaryColor3sEXT(-32768, 16384, 32767);
    print_floats("secondary colour 3sEXT", GL_CURRENT_SECONDARY_COLOR, 4);
    glFogCoordd(-2.5);
    print_floats("fog coordinate", GL_CURRENT_FOG_COORDINATE, 1);
    glPushAttrib(GL_CURRENT_BIT | GL_FOG_BIT | GL_POINT_BIT | GL_ENABLE_BIT);
    glFogCoordf(7.0f);
    glSecondaryColor3f(0, 0, 1);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glEnable(GL_COLOR_SUM);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
    printf("%-40s %d\n", "GL_COLOR_SUM enabled", glIsEnabled(GL_COLOR_SUM));
    print_ints("fog coordinate source set", GL_FOG_COORDINATE_SOURCE, 1);
    glPopAttrib();
    print_floats("fog coordinate after pop", GL_CURRENT_FOG_COORDINATE, 1);
    print_floats("secondary colour after pop", GL_CURRENT_SECONDARY_COLOR, 4);
    /* Not printed: GL_FOG_COORDINATE_SOURCE and GL_COLOR_SUM after the pop.
     * Mesa's glPopAttrib(GL_FOG_BIT) restores neither (attrib.c), where GL
     * 1.4's state tables put both in the fog group (GL_COLOR_SUM in fog and
     * enable); gerel restores them, tested in src/context/vertex_attribs.rs. */
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glDisable(GL_COLOR_SUM);
    print_floats("point size min after pop", GL_POINT_SIZE_MIN, 1);
    err("after GL 1.4 current values");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_LINEAR); err("fog coordinate source GL_LINEAR");
    print_floats("point size min", GL_POINT_SIZE_MIN, 1);
    print_floats("point size max", GL_POINT_SIZE_MAX, 1);
    print_floats("point fade threshold", GL_POINT_FADE_THRESHOLD_SIZE, 1);
    print_floats("point distance attenuation", GL_POINT_DISTANCE_ATTENUATION, 3);
    glPointParameterf(GL_POINT_SIZE_MIN, -1.0f); err("point size min -1");
    glPointParameterf(GL_POINT_SIZE_MAX, -0.5f); err("point size max -0.5");
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -2.0f); err("fade threshold -2");
    glPointParameterf(GL_POINT_SIZE, 3.0f); err("point parameter GL_POINT_SIZE");
    {
        GLint att[3] = { 1, 2, 3 };
        glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, att);
        print_floats("attenuation from integers", GL_POINT_DISTANCE_ATTENUATION, 3);
        glPointParameterfARB(GL_POINT_SIZE_MAX, 64.0f);
        glPointParameterfEXT(GL_POINT_FADE_THRESHOLD_SIZE, 3.5f);
        print_floats("point size max ARB", GL_POINT_SIZE_MAX, 1);
        print_floats("fade threshold EXT", GL_POINT_FADE_THRESHOLD_SIZE, 1);
        glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0f);
        print_floats("attenuation from one float", GL_POINT_DISTANCE_ATTENUATION, 3);
        glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);
        glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 1.0f);
    }
    err("after point parameters");
    glSecondaryColorPointer(2, GL_FLOAT, 0, colors); err("secondary colour array size 2");
    glSecondaryColorPointer(3, GL_BITMAP, 0, colors); err("secondary colour array GL_BITMAP");
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, -4, colors); err("secondary colour array stride -4");
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 4, colors); err("secondary colour array");
    print_ints("secondary array size", GL_SECONDARY_COLOR_ARRAY_SIZE, 1);
    print_ints("secondary array type", GL_SECONDARY_COLOR_ARRAY_TYPE, 1);
    print_ints("secondary array stride", GL_SECONDARY_COLOR_ARRAY_STRIDE, 1);
    glGetPointerv(GL_SECONDARY_COLOR_ARRAY_POINTER, &p);
    printf("%-40s %d\n", "secondary array pointer", p == (void *)colors);
    glFogCoordPointer(GL_INT, 0, fogs); err("fog coordinate array GL_INT");
    glFogCoordPointerEXT(GL_FLOAT, 8, fogs); err("fog coordinate array");
    print_ints("fog array type", GL_FOG_COORDINATE_ARRAY_TYPE, 1);
    print_ints("fog array stride", GL_FOG_COORDINATE_ARRAY_STRIDE, 1);
    glGetPointerv(GL_FOG_COORDINATE_ARRAY_POINTER, &p);
    printf("%-40s %d\n", "fog array pointer", p == (void *)fogs);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    printf("%-40s %d %d\n", "arrays enabled", glIsEnabled(GL_SECONDARY_COLOR_ARRAY), glIsEnabled(GL_FOG_COORDINATE_ARRAY));
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glFogCoordPointer(GL_DOUBLE, 0, fogs);
    glPopClientAttrib();
    printf("%-40s %d\n", "secondary array after client pop", glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    print_ints("fog array type after client pop", GL_FOG_COORDINATE_ARRAY_TYPE, 1);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    glMultiDrawArrays(GL_TRIANGLES, firsts, counts, -1); err("glMultiDrawArrays draws -1");
    glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 2); err("glMultiDrawArrays a count -1");
    glMultiDrawArrays(0x77, firsts, counts, 1); err("glMultiDrawArrays bad mode");
    glMultiDrawArraysEXT(GL_TRIANGLES, firsts, counts, 1); err("glMultiDrawArraysEXT");
    glBegin(GL_TRIANGLES);
    glSecondaryColor3f(0.5f, 0.5f, 0.5f);
    glFogCoordf(3.0f);
    err("attributes inside glBegin");
    glEnd();
    print_floats("secondary colour from glBegin", GL_CURRENT_SECONDARY_COLOR, 4);
    print_floats("fog coordinate from glBegin", GL_CURRENT_FOG_COORDINATE, 1);
    glBegin(GL_POINTS); glPointParameterf(GL_POINT_SIZE_MIN, 1.0f); err("glPointParameter inside glBegin"); glEnd();
    glSecondaryColor3f(0, 0, 0);
    glFogCoordf(0);
}

static void print_query(const char *what, GLuint q) {
    GLuint result = 12345, available = 7;
    GLint iresult = -1;
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &result);
    glGetQueryObjectiv(q, GL_QUERY_RESULT, &iresult);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT_AVAILABLE, &available);
    printf("%-40s %u %d %u\n", what, result, iresult, available);
}

static void quad(float x0, float y0, float x1, float y1, float z) {
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

/* GL 1.5's occlusion queries: what passes is counted, and the errors. */
static void occlusion_queries(void) {
    GLuint q[3] = { 0, 0, 0 };
    GLint v = -1;
    static const GLubyte bits[8] = { 0xff, 0x81, 0x81, 0xff, 0x18, 0x18, 0x3c, 0xff };
    static GLubyte pixels[10 * 7 * 4];
    glGetError();
    glGenQueries(3, q);
    printf("%-40s %u %u %u\n", "generated query names", q[0], q[1], q[2]);
    printf("%-40s %d\n", "generated name is a query", glIsQuery(q[0]));
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
    printf("%-40s %d\n", "query counter bits", v);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    printf("%-40s %d\n", "current query before", v);
    print_query("result of a query never begun", q[0]);
    err("result of a query never begun");

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION); glLoadIdentity();
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glClearColor(0, 0, 0, 0); glClearDepth(1.0); glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    quad(-0.5f, -0.5f, 0.5f, 0.5f, 0.0f);

    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    printf("%-40s %d\n", "current query while active", v);
    printf("%-40s %d\n", "active query is a query", glIsQuery(q[0]));
    print_query("result while active", q[0]);
    err("result while active");
    glBeginQuery(GL_SAMPLES_PASSED, q[1]); err("second glBeginQuery");
    /* Half behind the first quad, half in front of nothing. */
    quad(0.0f, -0.25f, 0.9f, 0.25f, 0.5f);
    /* A triangle, lines and points, all in front. */
    glBegin(GL_TRIANGLES); glVertex3f(-0.9f, -0.9f, -0.5f); glVertex3f(-0.2f, -0.8f, -0.5f); glVertex3f(-0.6f, -0.3f, -0.5f); glEnd();
    glBegin(GL_LINES); glVertex3f(-0.95f, 0.9f, -0.5f); glVertex3f(0.95f, 0.7f, -0.5f); glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS); glVertex3f(0.8f, -0.8f, -0.5f); glVertex3f(0.7f, 0.85f, -0.5f); glEnd();
    glPointSize(1.0f);
    glEndQuery(GL_SAMPLES_PASSED);
    print_query("quads, triangle, line, points", q[0]);
    printf("%-40s %d\n", "ended query is a query", glIsQuery(q[0]));

    /* Masked colour writes still count; failed tests do not. */
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    quad(-0.25f, -0.25f, 0.25f, 0.25f, -0.8f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    quad(-1.0f, -1.0f, 1.0f, 1.0f, -0.9f);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glColor4f(1, 1, 1, 0.25f);
    quad(-1.0f, -1.0f, 1.0f, 1.0f, -0.9f);
    glColor4f(1, 1, 1, 1);
    glDisable(GL_ALPHA_TEST);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 10, 10);
    quad(-1.0f, -1.0f, 1.0f, 1.0f, -0.95f);
    glDisable(GL_SCISSOR_TEST);
    glEndQuery(GL_SAMPLES_PASSED);
    print_query("masked, stencilled, alpha, scissored", q[1]);

    /* Pixel rectangles and bitmaps, with the depth test off. */
    glDisable(GL_DEPTH_TEST);
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    glRasterPos2f(-0.5f, -0.5f);
    glDrawPixels(10, 7, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glBitmap(8, 8, 0, 0, 0, 0, bits);
    glEndQuery(GL_SAMPLES_PASSED);
    print_query("glDrawPixels and glBitmap", q[2]);

    /* Errors. */
    glBeginQuery(GL_SAMPLES_PASSED, 0); err("glBeginQuery of name 0");
    glBeginQuery(GL_TEXTURE_2D, q[0]); err("glBeginQuery of a bad target");
    glEndQuery(GL_SAMPLES_PASSED); err("glEndQuery with none active");
    glEndQuery(GL_TEXTURE_2D); err("glEndQuery of a bad target");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v); err("glGetQueryiv bad pname");
    glGetQueryObjectuiv(q[0], GL_CURRENT_QUERY, (GLuint *)&v); err("glGetQueryObjectuiv bad pname");
    glGetQueryObjectuiv(0, GL_QUERY_RESULT, (GLuint *)&v); err("result of query 0");
    glGetQueryObjectuiv(999, GL_QUERY_RESULT, (GLuint *)&v); err("result of an unknown name");
    glGenQueries(-1, q); err("glGenQueries(-1)");
    glDeleteQueries(-1, q); err("glDeleteQueries(-1)");
    /* A name never generated (compatibility contexts take it). */
    glBeginQuery(GL_SAMPLES_PASSED, 777); err("glBeginQuery of an ungenerated name");
    glDeleteQueries(1, &q[0]);
    glDeleteQueries(1, (const GLuint[]){ 777 });
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    printf("%-40s %d\n", "current query after deleting it", v);
    printf("%-40s %d %d\n", "deleted names are queries", glIsQuery(q[0]), glIsQuery(777));
    glEndQuery(GL_SAMPLES_PASSED); err("glEndQuery after deleting the active");
    glDeleteQueries(2, &q[1]);
    err("after occlusion queries");
    glBegin(GL_POINTS); glBeginQuery(GL_SAMPLES_PASSED, q[0]); glEnd(); err("glBeginQuery inside glBegin");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    printf("%-40s %d\n", "current query after that", v);
    glBegin(GL_POINTS); glEndQuery(GL_SAMPLES_PASSED); glEnd(); err("glEndQuery inside glBegin");
    glEndQuery(GL_SAMPLES_PASSED); glGetError();
}

/* Entry points under their core and extension names, as programs look them up
 * after reading the extension string (every one present on both). */
static void proc_addresses(void) {
    static const char *const names[] = {
        "glSecondaryColor3f", "glSecondaryColor3fEXT", "glSecondaryColor3ubvEXT", "glSecondaryColorPointerEXT",
        "glFogCoordf", "glFogCoordfEXT", "glFogCoorddvEXT", "glFogCoordPointerEXT",
        "glPointParameterf", "glPointParameterfARB", "glPointParameterfvEXT", "glPointParameteri",
        "glMultiDrawArrays", "glMultiDrawArraysEXT", "glMultiDrawElementsEXT",
        "glLockArraysEXT", "glUnlockArraysEXT", "glPolygonOffsetEXT",
        "glLoadTransposeMatrixfARB", "glMultTransposeMatrixdARB", "glBindTextureEXT", "glGenTexturesEXT",
        "glDeleteTexturesEXT", "glIsTextureEXT", "glAreTexturesResidentEXT", "glPrioritizeTexturesEXT",
        "glCopyTexSubImage2DEXT", "glTexSubImage2DEXT", "glDrawRangeElementsEXT", "glWindowPos2iMESA",
        "glWindowPos3fvMESA", "glTexImage3DEXT", "glCompressedTexImage2DARB",
        "glGenQueries", "glGenQueriesARB", "glBeginQueryARB", "glGetQueryObjectuivARB",
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        printf("%-40s %d\n", names[i], OSMesaGetProcAddress(names[i]) != NULL);
}

int main(void) {
    static unsigned char image[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, image, GL_UNSIGNED_BYTE, W, H)) {
        printf("no context\n");
        return 1;
    }
    printf("%-40s %p\n", "current context is the one created", (void *)(OSMesaGetCurrentContext() == ctx ? (void *)1 : 0));
    errors();
    state();
    lists();
    fragment_ops();
    draw();
    printf("%-40s %08lx\n", "OSMesa buffer after glFinish", checksum(image, sizeof image));
    read_back();
    read_transfer();
    pbo_errors();
    textures_pixels_buffers();
    selection_and_objects();
    gl14_attribs();
    occlusion_queries();
    proc_addresses();
    OSMesaDestroyContext(ctx);
    return 0;
}
