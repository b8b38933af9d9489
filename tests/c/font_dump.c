/* Writes src/glut/font_data.rs from the system's freeglut (libglut.so.3):
 * the glyphs of its seven bitmap and two stroke fonts, read from the font
 * tables the library exports (fgFont*, fgStroke*), so gerel draws freeglut's
 * glyphs. tests/glut_fonts.rs builds this against -lglut, runs it and checks
 * the committed file is what it prints (GEREL_WRITE_FONTS=1 rewrites it).
 *
 * The structures are freeglut 3.4's (fg_internal.h): a bitmap font is its
 * name, character count, height, a table of faces and the glyph origin; a
 * face is its width in pixels followed by `height` rows of ceil(width / 8)
 * bytes, bottom row first. A stroke font is a name, character count, height
 * and a table of characters, each an advance and line strips of vertices. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    char *name;
    int quantity;
    int height;
    const unsigned char **characters;
    float xorig, yorig;
} BitmapFont;

typedef struct {
    float x, y;
} StrokeVertex;
typedef struct {
    int number;
    const StrokeVertex *vertices;
} StrokeStrip;
typedef struct {
    float right;
    int number;
    const StrokeStrip *strips;
} StrokeChar;
typedef struct {
    char *name;
    int quantity;
    float height;
    const StrokeChar **characters;
} StrokeFont;

extern BitmapFont fgFontFixed8x13, fgFontFixed9x15, fgFontHelvetica10, fgFontHelvetica12, fgFontHelvetica18,
    fgFontTimesRoman10, fgFontTimesRoman24;
extern StrokeFont fgStrokeRoman, fgStrokeMonoRoman;

static void fail(const char *what) {
    fprintf(stderr, "font_dump: %s\n", what);
    exit(1);
}

/* The shortest fixed-point decimal that reads back as the same float. */
static void put_float(float v) {
    char text[64];
    for (int decimals = 0; decimals <= 12; decimals++) {
        snprintf(text, sizeof text, "%.*f", decimals, v);
        float back = strtof(text, NULL);
        if (memcmp(&back, &v, sizeof v) == 0) {
            fputs(text, stdout);
            if (!strchr(text, '.'))
                fputs(".0", stdout);
            return;
        }
    }
    fail("a float with no short decimal");
}

static int face_len(const BitmapFont *f, const unsigned char *face) {
    return 1 + (face[0] + 7) / 8 * f->height;
}

static void bitmap_font(const char *rust_name, const BitmapFont *f) {
    if (f->quantity != 256)
        fail("a bitmap font without 256 characters");
    int total = 0;
    for (int c = 0; c < 256; c++) {
        if (!f->characters[c])
            fail("a bitmap font with a missing face");
        total += face_len(f, f->characters[c]);
    }
    printf("\n/// `%s`\npub static %s: BitmapFont = BitmapFont {\n", f->name, rust_name);
    printf("    name: \"%s\",\n    height: %d,\n    origin: [", f->name, f->height);
    put_float(f->xorig);
    printf(", ");
    put_float(f->yorig);
    printf("],\n    offsets: [");
    int at = 0;
    for (int c = 0; c < 256; c++) {
        if (c % 16)
            printf(", %d", at);
        else
            printf("%s\n        %d", c ? "," : "", at);
        at += face_len(f, f->characters[c]);
    }
    printf(",\n    ],\n    faces: &unhex::<%d>(concat!(\n", total);
    for (int c = 0; c < 256; c++) {
        const unsigned char *face = f->characters[c];
        printf("        \"");
        for (int i = 0; i < face_len(f, face); i++)
            printf("%02x", face[i]);
        printf("\", // 0x%02x\n", c);
    }
    printf("    )),\n};\n");
}

static void stroke_font(const char *rust_name, const StrokeFont *f) {
    printf("\n/// `%s`\npub static %s: StrokeFont = StrokeFont {\n", f->name, rust_name);
    printf("    name: \"%s\",\n    height: ", f->name);
    put_float(f->height);
    printf(",\n    characters: &[\n");
    for (int c = 0; c < f->quantity; c++) {
        const StrokeChar *ch = f->characters[c];
        if (!ch) {
            printf("        None, // 0x%02x\n", c);
            continue;
        }
        printf("        // 0x%02x\n        Some(StrokeChar {\n            right: ", c);
        put_float(ch->right);
        printf(",\n            strips: &[");
        int strips = 0;
        for (int s = 0; s < ch->number; s++) {
            const StrokeStrip *strip = &ch->strips[s];
            /* A strip of no vertices (a glBegin and glEnd alone) draws nothing. */
            if (strip->number == 0)
                continue;
            printf("\n                &[");
            for (int v = 0; v < strip->number; v++) {
                printf(v ? ", [" : "[");
                put_float(strip->vertices[v].x);
                printf(", ");
                put_float(strip->vertices[v].y);
                printf("]");
            }
            printf("],");
            strips++;
        }
        printf(strips ? "\n            ],\n        }),\n" : "],\n        }),\n");
    }
    printf("    ],\n};\n");
}

int main(void) {
    printf("//! freeglut 3.4's font glyphs: written by tests/c/font_dump.c from the system's\n"
           "//! libglut (`GEREL_WRITE_FONTS=1 cargo test --test glut_fonts`); do not edit.\n"
           "//! The glyphs are the X11 fonts freeglut's own tables were made from (XFree86/MIT\n"
           "//! licence) and the Hershey-derived stroke fonts of GLUT.\n\n"
           "use super::fonts::{BitmapFont, StrokeChar, StrokeFont, unhex};\n");
    bitmap_font("FIXED_8_BY_13", &fgFontFixed8x13);
    bitmap_font("FIXED_9_BY_15", &fgFontFixed9x15);
    bitmap_font("HELVETICA_10", &fgFontHelvetica10);
    bitmap_font("HELVETICA_12", &fgFontHelvetica12);
    bitmap_font("HELVETICA_18", &fgFontHelvetica18);
    bitmap_font("TIMES_ROMAN_10", &fgFontTimesRoman10);
    bitmap_font("TIMES_ROMAN_24", &fgFontTimesRoman24);
    stroke_font("ROMAN", &fgStrokeRoman);
    stroke_font("MONO_ROMAN", &fgStrokeMonoRoman);
    return 0;
}
