/* The GL 1.2 imaging subset (GL_ARB_imaging), as Mesa 22 has it: every
 * entry point exported and callable, none implemented (each records
 * GL_INVALID_OPERATION and writes nothing back); the subset's enables,
 * queries, matrix mode and pixel-transfer names as Mesa answers them. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void report(const char *what) {
    GLenum e = glGetError();
    printf("%-44s 0x%04x\n", what, e);
    while (glGetError() != GL_NO_ERROR) {
    }
}

static void written(const char *what, const GLfloat *v, int n, GLfloat sentinel) {
    int changed = 0;
    for (int i = 0; i < n; i++) {
        changed += v[i] != sentinel;
    }
    printf("%-44s %d changed\n", what, changed);
}

int main(void) {
    static GLubyte buffer[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 64, 64)) {
        return 1;
    }
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    printf("%-44s %d\n", "GL_ARB_imaging advertised", strstr(ext, "GL_ARB_imaging") != NULL);

    static GLubyte table[256 * 4];
    static GLfloat image[16 * 16 * 4];
    GLfloat out[64];
    GLint iout[64];
    for (int i = 0; i < 64; i++) {
        out[i] = -7.0f;
        iout[i] = -7;
    }

    glColorTable(GL_COLOR_TABLE, GL_RGBA, 256, GL_RGBA, GL_UNSIGNED_BYTE, table);
    report("glColorTable");
    glColorSubTable(GL_COLOR_TABLE, 0, 16, GL_RGBA, GL_UNSIGNED_BYTE, table);
    report("glColorSubTable");
    glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, image);
    report("glColorTableParameterfv");
    glColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_BIAS, iout);
    report("glColorTableParameteriv");
    glCopyColorTable(GL_COLOR_TABLE, GL_RGBA, 0, 0, 16);
    report("glCopyColorTable");
    glCopyColorSubTable(GL_COLOR_TABLE, 0, 0, 0, 16);
    report("glCopyColorSubTable");
    glGetColorTable(GL_COLOR_TABLE, GL_RGBA, GL_FLOAT, out);
    report("glGetColorTable");
    glGetColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, out);
    report("glGetColorTableParameterfv");
    glGetColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, iout);
    report("glGetColorTableParameteriv");

    glConvolutionFilter1D(GL_CONVOLUTION_1D, GL_RGBA, 3, GL_RGBA, GL_FLOAT, image);
    report("glConvolutionFilter1D");
    glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 3, 3, GL_RGBA, GL_FLOAT, image);
    report("glConvolutionFilter2D");
    glSeparableFilter2D(GL_SEPARABLE_2D, GL_RGBA, 3, 3, GL_RGBA, GL_FLOAT, image, image);
    report("glSeparableFilter2D");
    glConvolutionParameterf(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, (GLfloat)GL_CONSTANT_BORDER);
    report("glConvolutionParameterf");
    glConvolutionParameterfv(GL_CONVOLUTION_2D, GL_CONVOLUTION_FILTER_SCALE, image);
    report("glConvolutionParameterfv");
    glConvolutionParameteri(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REPLICATE_BORDER);
    report("glConvolutionParameteri");
    glConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_FILTER_BIAS, iout);
    report("glConvolutionParameteriv");
    glCopyConvolutionFilter1D(GL_CONVOLUTION_1D, GL_RGBA, 0, 0, 3);
    report("glCopyConvolutionFilter1D");
    glCopyConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 0, 0, 3, 3);
    report("glCopyConvolutionFilter2D");
    glGetConvolutionFilter(GL_CONVOLUTION_2D, GL_RGBA, GL_FLOAT, out);
    report("glGetConvolutionFilter");
    glGetConvolutionParameterfv(GL_CONVOLUTION_2D, GL_CONVOLUTION_WIDTH, out);
    report("glGetConvolutionParameterfv");
    glGetConvolutionParameteriv(GL_CONVOLUTION_2D, GL_MAX_CONVOLUTION_WIDTH, iout);
    report("glGetConvolutionParameteriv");
    glGetSeparableFilter(GL_SEPARABLE_2D, GL_RGBA, GL_FLOAT, out, out + 16, out + 32);
    report("glGetSeparableFilter");

    glHistogram(GL_HISTOGRAM, 256, GL_RGBA, GL_FALSE);
    report("glHistogram");
    glMinmax(GL_MINMAX, GL_RGBA, GL_FALSE);
    report("glMinmax");
    glResetHistogram(GL_HISTOGRAM);
    report("glResetHistogram");
    glResetMinmax(GL_MINMAX);
    report("glResetMinmax");
    glGetHistogram(GL_HISTOGRAM, GL_TRUE, GL_RGBA, GL_FLOAT, out);
    report("glGetHistogram");
    glGetHistogramParameterfv(GL_HISTOGRAM, GL_HISTOGRAM_WIDTH, out);
    report("glGetHistogramParameterfv");
    glGetHistogramParameteriv(GL_HISTOGRAM, GL_HISTOGRAM_WIDTH, iout);
    report("glGetHistogramParameteriv");
    glGetMinmax(GL_MINMAX, GL_TRUE, GL_RGBA, GL_FLOAT, out);
    report("glGetMinmax");
    glGetMinmaxParameterfv(GL_MINMAX, GL_MINMAX_FORMAT, out);
    report("glGetMinmaxParameterfv");
    glGetMinmaxParameteriv(GL_MINMAX, GL_MINMAX_SINK, iout);
    report("glGetMinmaxParameteriv");
    written("the getters' outputs", out, 64, -7.0f);
    int ichanged = 0;
    for (int i = 0; i < 64; i++) {
        ichanged += iout[i] != -7;
    }
    printf("%-44s %d changed\n", "the integer getters' outputs", ichanged);

    /* Inside glBegin/glEnd and while compiling a list: the same error, at once. */
    glBegin(GL_POINTS);
    glHistogram(GL_HISTOGRAM, 256, GL_RGBA, GL_FALSE);
    glEnd();
    report("glHistogram inside glBegin");
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColorTable(GL_COLOR_TABLE, GL_RGBA, 256, GL_RGBA, GL_UNSIGNED_BYTE, table);
    report("glColorTable while compiling");
    glEndList();
    glCallList(list);
    report("glCallList of it");

    /* The subset's state names. */
    static const struct { GLenum e; const char *name; } caps[] = {
        {GL_COLOR_TABLE, "GL_COLOR_TABLE"},
        {GL_POST_CONVOLUTION_COLOR_TABLE, "GL_POST_CONVOLUTION_COLOR_TABLE"},
        {GL_POST_COLOR_MATRIX_COLOR_TABLE, "GL_POST_COLOR_MATRIX_COLOR_TABLE"},
        {GL_CONVOLUTION_1D, "GL_CONVOLUTION_1D"},
        {GL_CONVOLUTION_2D, "GL_CONVOLUTION_2D"},
        {GL_SEPARABLE_2D, "GL_SEPARABLE_2D"},
        {GL_HISTOGRAM, "GL_HISTOGRAM"},
        {GL_MINMAX, "GL_MINMAX"},
    };
    char line[96];
    for (unsigned i = 0; i < sizeof caps / sizeof caps[0]; i++) {
        glEnable(caps[i].e);
        snprintf(line, sizeof line, "glEnable(%s)", caps[i].name);
        report(line);
        GLboolean on = glIsEnabled(caps[i].e);
        snprintf(line, sizeof line, "glIsEnabled(%s) = %d", caps[i].name, on);
        report(line);
        glDisable(caps[i].e);
        snprintf(line, sizeof line, "glDisable(%s)", caps[i].name);
        report(line);
    }
    static const struct { GLenum e; const char *name; } queries[] = {
        {GL_COLOR_MATRIX, "GL_COLOR_MATRIX"},
        {GL_COLOR_MATRIX_STACK_DEPTH, "GL_COLOR_MATRIX_STACK_DEPTH"},
        {GL_MAX_COLOR_MATRIX_STACK_DEPTH, "GL_MAX_COLOR_MATRIX_STACK_DEPTH"},
        {GL_POST_COLOR_MATRIX_RED_SCALE, "GL_POST_COLOR_MATRIX_RED_SCALE"},
        {GL_POST_COLOR_MATRIX_ALPHA_BIAS, "GL_POST_COLOR_MATRIX_ALPHA_BIAS"},
        {GL_POST_CONVOLUTION_RED_SCALE, "GL_POST_CONVOLUTION_RED_SCALE"},
        {GL_POST_CONVOLUTION_ALPHA_BIAS, "GL_POST_CONVOLUTION_ALPHA_BIAS"},
        {GL_MAX_CONVOLUTION_WIDTH, "GL_MAX_CONVOLUTION_WIDTH"},
        {GL_BLEND_COLOR, "GL_BLEND_COLOR"},
        {GL_BLEND_EQUATION, "GL_BLEND_EQUATION"},
    };
    for (unsigned i = 0; i < sizeof queries / sizeof queries[0]; i++) {
        for (int k = 0; k < 16; k++) {
            out[k] = -7.0f;
        }
        glGetFloatv(queries[i].e, out);
        snprintf(line, sizeof line, "glGetFloatv(%s) = %g", queries[i].name, out[0]);
        report(line);
    }
    glMatrixMode(GL_COLOR);
    report("glMatrixMode(GL_COLOR)");
    GLint mode = 0;
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    printf("%-44s 0x%04x\n", "GL_MATRIX_MODE after it", mode);
    static const struct { GLenum e; const char *name; } transfer[] = {
        {GL_POST_COLOR_MATRIX_RED_SCALE, "GL_POST_COLOR_MATRIX_RED_SCALE"},
        {GL_POST_COLOR_MATRIX_BLUE_BIAS, "GL_POST_COLOR_MATRIX_BLUE_BIAS"},
        {GL_POST_CONVOLUTION_GREEN_SCALE, "GL_POST_CONVOLUTION_GREEN_SCALE"},
        {GL_POST_CONVOLUTION_ALPHA_BIAS, "GL_POST_CONVOLUTION_ALPHA_BIAS"},
    };
    for (unsigned i = 0; i < sizeof transfer / sizeof transfer[0]; i++) {
        glPixelTransferf(transfer[i].e, 2.0f);
        snprintf(line, sizeof line, "glPixelTransferf(%s)", transfer[i].name);
        report(line);
    }

    /* Called through the address lookup under their extensions' names. */
    typedef void (*histogram_fn)(GLenum, GLsizei, GLenum, GLboolean);
    typedef void (*reset_fn)(GLenum);
    histogram_fn histogram_ext = (histogram_fn)OSMesaGetProcAddress("glHistogramEXT");
    reset_fn reset_ext = (reset_fn)OSMesaGetProcAddress("glResetMinmaxEXT");
    if (histogram_ext && reset_ext) {
        histogram_ext(GL_HISTOGRAM, 256, GL_RGBA, GL_FALSE);
        report("glHistogramEXT");
        reset_ext(GL_MINMAX);
        report("glResetMinmaxEXT");
    }

    /* Compressed 3-D images: no format gerel or this check names is compressed. */
    glCompressedTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, 64, image);
    report("glCompressedTexImage3D(GL_RGBA)");
    glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 4, GL_RGBA, 64, image);
    report("glCompressedTexSubImage3D(GL_RGBA)");
    glCompressedTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 4, GL_RGBA, 64, image);
    report("glCompressedTexSubImage3D(2D, GL_RGBA)");
    glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 4, GL_COMPRESSED_RGBA, 64, image);
    report("glCompressedTexSubImage3D(GL_COMPRESSED_RGBA)");
    /* The sub-image calls of the other dimensions, against no compressed image. */
    glCompressedTexSubImage1D(GL_TEXTURE_1D, 0, 0, 4, GL_COMPRESSED_RGB, 8, image);
    report("glCompressedTexSubImage1D");
    static const struct { GLenum target, format; const char *name; } subs[] = {
        {GL_TEXTURE_2D, GL_RGBA, "2D, GL_RGBA"},
        {GL_TEXTURE_2D, GL_COMPRESSED_RGB, "2D, GL_COMPRESSED_RGB"},
        {GL_TEXTURE_2D, GL_COMPRESSED_INTENSITY, "2D, GL_COMPRESSED_INTENSITY"},
        {GL_TEXTURE_2D, 0x83F1, "2D, DXT1 (no image)"},
        {GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, GL_LUMINANCE, "cube face, GL_LUMINANCE"},
        {GL_TEXTURE_3D, GL_RGBA, "3D, GL_RGBA"},
        {GL_TEXTURE_1D, GL_RGBA, "1D, GL_RGBA"},
    };
    for (unsigned i = 0; i < sizeof subs / sizeof subs[0]; i++) {
        /* 4x4 texels: 8 bytes, a DXT1 block's size (Mesa checks the size first). */
        glCompressedTexSubImage2D(subs[i].target, 0, 0, 0, 4, 4, subs[i].format, 8, image);
        snprintf(line, sizeof line, "glCompressedTexSubImage2D(%s)", subs[i].name);
        report(line);
    }

    /* The entry points by name, as programs that check for the subset ask. */
    static const char *names[] = {"glColorTable", "glColorTableEXT", "glColorTableSGI", "glColorSubTableEXT",
                                  "glConvolutionFilter2D", "glConvolutionFilter2DEXT", "glSeparableFilter2DEXT",
                                  "glHistogram", "glHistogramEXT", "glGetMinmaxEXT", "glResetMinmaxEXT",
                                  "glGetColorTableParameterivSGI", "glCopyColorTableSGI"};
    for (unsigned i = 0; i < sizeof names / sizeof names[0]; i++) {
        snprintf(line, sizeof line, "OSMesaGetProcAddress(%s)", names[i]);
        printf("%-44s %d\n", line, OSMesaGetProcAddress(names[i]) != NULL);
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
