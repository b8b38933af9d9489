/* Every glyph of GLUT's nine fonts, drawn and measured; built once against
 * gerel and once against the system's freeglut and Mesa (tests/glut_fonts.rs),
 * the two runs must print the same measures and read back the same pixels.
 *
 * Usage: glut_fonts OUT.rgba — writes one 512x512 RGBA image per pass to
 * OUT.rgba and the measures to stdout, then exits from the display callback. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SIZE 512

static const char *out_path;
static FILE *out;

static void *const bitmap_fonts[] = {
    GLUT_BITMAP_8_BY_13,        GLUT_BITMAP_9_BY_15,        GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
    GLUT_BITMAP_HELVETICA_18,   GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24,
};
static void *const stroke_fonts[] = {GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN};

static void begin_pass(void) {
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void end_pass(void) {
    static unsigned char pixels[SIZE * SIZE * 4];
    glFinish();
    glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    fwrite(pixels, 1, sizeof pixels, out);
}

/* Characters first..last of a bitmap font, a line each time the next would
 * pass the right edge; glutBitmapWidth decides, as a program would. */
static void bitmap_glyphs(void *font, int first, int last, int *y) {
    int height = glutBitmapHeight(font), x = 4;
    glRasterPos2i(x, *y);
    for (int c = first; c <= last; c++) {
        int w = glutBitmapWidth(font, c);
        if (x + w > SIZE - 4) {
            x = 4;
            *y -= height;
            glRasterPos2i(x, *y);
        }
        glutBitmapCharacter(font, c);
        x += w;
    }
    *y -= height + 2;
}

static void bitmap_passes(void) {
    for (int f = 0; f < 7; f++) {
        void *font = bitmap_fonts[f];
        printf("bitmap %d: height %d, widths", f, glutBitmapHeight(font));
        for (int c = -1; c <= 256; c++)
            printf(" %d", glutBitmapWidth(font, c));
        printf("\n");
        begin_pass();
        glColor3f(1.0f, 1.0f, 0.8f);
        int y = SIZE - 20;
        bitmap_glyphs(font, 1, 255, &y);
        /* A string with newlines, from the middle of a line. */
        const unsigned char text[] = "Light, shadow\nand material:\n\tglutBitmapString";
        glRasterPos2i(40, y - 10);
        glutBitmapString(font, text);
        printf("  length %d\n", glutBitmapLength(font, text));
        end_pass();
    }
}

/* The unpack state a program left set does not change the glyphs, and is
 * still set after them. */
static void pixel_store_pass(void) {
    begin_pass();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glColor3f(0.5f, 1.0f, 0.5f);
    int y = SIZE - 30;
    bitmap_glyphs(GLUT_BITMAP_TIMES_ROMAN_24, 'A', 'z', &y);
    GLint v[5];
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &v[0]);
    glGetIntegerv(GL_UNPACK_LSB_FIRST, &v[1]);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v[2]);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &v[3]);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &v[4]);
    printf("unpack state after: %d %d %d %d %d\n", v[0], v[1], v[2], v[3], v[4]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    end_pass();
}

/* Characters 0..127 of a stroke font, scaled, in rows of 16; then strings. */
static void stroke_pass(void *font, int join_dots) {
    printf("stroke: height %g, widths", glutStrokeHeight(font));
    for (int c = -1; c <= 128; c++)
        printf(" %d/%g", glutStrokeWidth(font, c), glutStrokeWidthf(font, c));
    printf("\n");
    begin_pass();
    glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, join_dots);
    printf("  join dots %d\n", glutGet(GLUT_STROKE_FONT_DRAW_JOIN_DOTS));
    glColor3f(1.0f, 0.9f, 0.6f);
    for (int c = 0; c < 128; c++) {
        glPushMatrix();
        glTranslatef(8.0f + (c % 16) * 31.0f, SIZE - 30.0f - (c / 16) * 36.0f, 0.0f);
        glScalef(0.2f, 0.2f, 1.0f);
        glutStrokeCharacter(font, c);
        glPopMatrix();
    }
    const unsigned char text[] = "Phong: ambient\n+ diffuse + specular";
    glPushMatrix();
    glTranslatef(10.0f, 170.0f, 0.0f);
    glScalef(0.18f, 0.18f, 1.0f);
    glutStrokeString(font, text);
    glPopMatrix();
    printf("  length %d/%g\n", glutStrokeLength(font, text), glutStrokeLengthf(font, text));
    /* A rotated, thick line string, as titles are drawn. */
    glLineWidth(2.0f);
    glPushMatrix();
    glTranslatef(30.0f, 20.0f, 0.0f);
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.3f, 0.3f, 1.0f);
    glutStrokeString(font, (const unsigned char *)"gerel 0123");
    glPopMatrix();
    glLineWidth(1.0f);
    glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 0);
    end_pass();
}

static void display(void) {
    out = fopen(out_path, "wb");
    if (!out) {
        perror(out_path);
        exit(1);
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SIZE, 0.0, SIZE, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glReadBuffer(GL_BACK);
    bitmap_passes();
    pixel_store_pass();
    stroke_pass(GLUT_STROKE_ROMAN, 0);
    stroke_pass(GLUT_STROKE_MONO_ROMAN, 1);
    /* Stroke fonts through the bitmap calls and the other way round: a
     * warning, nothing drawn, 0 measured. */
    printf("wrong kind: %d %g\n", glutBitmapWidth(stroke_fonts[0], 'a'), glutStrokeWidthf(bitmap_fonts[0], 'a'));
    printf("gl error %d\n", (int)glGetError());
    fclose(out);
    fflush(stdout);
    exit(0);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUT.rgba\n", argv[0]);
        return 2;
    }
    out_path = argv[1];
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
    glutInitWindowSize(SIZE, SIZE);
    glutCreateWindow("glut_fonts");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
