/* A GLUT_RGB window has no alpha bits (freeglut asks GLX for alpha only
 * with GLUT_ALPHA; GLUT_RGBA is GLUT_RGB): alpha is never stored and reads
 * as 1, so destination-alpha blending, glReadPixels, glCopyPixels,
 * glCopyTexImage2D and the accumulation buffer all see 1 there. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static const char *out_path;

static void rect(float x0, float y0, float x1, float y1) { glRectf(x0, y0, x1, y1); }

/* The pixel at the centre of the unit square (x, y) of the 8x8 grid. */
static void print_pixel(const char *what, int x, int y) {
    unsigned char px[4];
    glReadPixels(x * 8 + 4, y * 8 + 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("%s: %d %d %d %d\n", what, px[0], px[1], px[2], px[3]);
}

static void display(void) {
    GLint bits[2];
    glGetIntegerv(GL_ALPHA_BITS, &bits[0]);
    glGetIntegerv(GL_RED_BITS, &bits[1]);
    printf("alpha bits %d, red bits %d\n", bits[0], bits[1]);
    glClearColor(0.1f, 0.2f, 0.3f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    print_pixel("cleared with alpha 0", 2, 2);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(0, 8, 0, 8, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    /* Alpha written by a plain draw, then used by destination-alpha blends. */
    glColor4f(0.9f, 0.5f, 0.1f, 0.25f);
    rect(0, 0, 8, 2);
    print_pixel("drawn with alpha 0.25", 1, 1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
    glColor4f(0.2f, 0.9f, 0.4f, 0.5f);
    rect(0, 0, 4, 2);
    print_pixel("DST_ALPHA, ONE_MINUS_DST_ALPHA", 1, 1);
    glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA);
    rect(4, 0, 8, 2);
    print_pixel("ONE_MINUS_DST_ALPHA, DST_ALPHA", 5, 1);
    /* Saturate: min(As, 1 - Ad) = 0 with an alpha of 1 in the buffer. */
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
    glColor4f(1.0f, 1.0f, 1.0f, 0.6f);
    rect(0, 2, 8, 3);
    print_pixel("SRC_ALPHA_SATURATE, ONE", 1, 2);
    /* Transparency with the source's alpha needs no destination alpha. */
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 0.0f, 0.0f, 0.3f);
    rect(0, 3, 8, 4);
    print_pixel("SRC_ALPHA, ONE_MINUS_SRC_ALPHA", 1, 3);
    glDisable(GL_BLEND);
    /* A smooth-shaded triangle with varying alpha: the wide path. */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 0); glVertex2f(0, 4);
    glColor4f(0, 1, 0, 0.5f); glVertex2f(8, 4);
    glColor4f(0, 0, 1, 1); glVertex2f(4, 6);
    glEnd();
    print_pixel("smooth triangle", 4, 4);
    /* glColorMask with alpha off, then on. */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    glColor4f(0.5f, 0.5f, 0.5f, 0.0f);
    rect(0, 6, 2, 7);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    print_pixel("masked alpha", 1, 6);
    /* Pixel rectangles. */
    {
        static const GLubyte img[4 * 4] = {10, 20, 30, 0, 40, 50, 60, 64, 70, 80, 90, 128, 100, 110, 120, 255};
        glPixelZoom(8, 8);
        glRasterPos2i(2, 6);
        glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
        print_pixel("glDrawPixels with alpha 0", 2, 6);
        glPixelZoom(1, 1);
        glRasterPos2i(4, 6);
        glCopyPixels(16, 48, 16, 16, GL_COLOR);
        print_pixel("glCopyPixels", 4, 6);
    }
    /* A texture copied from the buffer has alpha 1: modulated onto a quad
     * drawn with blending it is opaque. */
    {
        GLuint tex;
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 64, 64, 0);
        glEnable(GL_TEXTURE_2D);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glColor4f(1, 1, 1, 1);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex2f(6, 6);
        glTexCoord2f(1, 0); glVertex2f(8, 6);
        glTexCoord2f(1, 1); glVertex2f(8, 8);
        glTexCoord2f(0, 1); glVertex2f(6, 8);
        glEnd();
        glDisable(GL_BLEND);
        glDisable(GL_TEXTURE_2D);
        glDeleteTextures(1, &tex);
        print_pixel("copied texture, blended", 7, 7);
    }
    glFlush();
    {
        static unsigned char all[64 * 64 * 4];
        FILE *f = fopen(out_path, "wb");
        glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, all);
        if (!f || fwrite(all, 1, sizeof all, f) != sizeof all) {
            perror(out_path);
            exit(1);
        }
        fclose(f);
    }
    printf("GLUT_WINDOW_ALPHA_SIZE %d\n", glutGet(GLUT_WINDOW_ALPHA_SIZE));
    exit(0);
}

/* argv[1]: where the window's pixels go (RGBA, bottom row first). */
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTPUT.rgba\n", argv[0]);
        return 2;
    }
    out_path = argv[1];
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(64, 64);
    glutCreateWindow("alpha-less visual");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
