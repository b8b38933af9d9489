/*
 * glu_tess_check.c: the GLU tessellator against libGLU. Every case's
 * callbacks are printed as they come (primitive, vertex ids, edge flags,
 * combine requests with their coordinates, weights and sources, errors),
 * then the case is drawn through the same callbacks into an OSMesa buffer
 * with colours interpolated at the combined vertices, and a hash of the
 * pixels printed. Linked against gerel and against libGLU + OSMesa, both
 * must print the same lines.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 96
#define POOL 8192

typedef struct {
   GLdouble xyz[3];
   GLfloat rgb[3];
   int id;
} Vertex;

static Vertex pool[POOL];
static int used;
static int drawing; /* forward the callbacks to GL too */
static GLubyte pixels[W * H * 4];
static int polygon_tag = 42;

static Vertex *new_vertex(double x, double y, double z)
{
   Vertex *v = &pool[used % POOL];
   v->xyz[0] = x;
   v->xyz[1] = y;
   v->xyz[2] = z;
   v->rgb[0] = (float)((used * 37) % 11) / 10.0f;
   v->rgb[1] = (float)((used * 53) % 7) / 6.0f;
   v->rgb[2] = (float)((used * 17) % 5) / 4.0f;
   v->id = used++;
   return v;
}

static void GLAPIENTRY on_begin(GLenum type)
{
   printf(" begin %#x", type);
   if (drawing)
      glBegin(type);
}

static void GLAPIENTRY on_edge_flag(GLboolean flag)
{
   printf(" flag %d", flag);
   if (drawing)
      glEdgeFlag(flag);
}

static void GLAPIENTRY on_vertex(void *data)
{
   Vertex *v = data;
   printf(" %d", v->id);
   if (drawing) {
      glColor3fv(v->rgb);
      glVertex3dv(v->xyz);
   }
}

static void GLAPIENTRY on_end(void)
{
   printf(" end\n");
   if (drawing)
      glEnd();
}

static void GLAPIENTRY on_error(GLenum code)
{
   printf(" error %u %s\n", code, (const char *)gluErrorString(code));
}

static void GLAPIENTRY on_combine(GLdouble coords[3], void *data[4], GLfloat weight[4], void **out)
{
   Vertex *v = new_vertex(coords[0], coords[1], coords[2]);
   printf(" combine %d (%.17g %.17g %.17g) from", v->id, coords[0], coords[1], coords[2]);
   for (int c = 0; c < 3; c++)
      v->rgb[c] = 0;
   for (int i = 0; i < 4; i++) {
      Vertex *s = data[i];
      printf(" %d:%.9g", s ? s->id : -1, weight[i]);
      if (s)
         for (int c = 0; c < 3; c++)
            v->rgb[c] += weight[i] * s->rgb[c];
   }
   printf("\n");
   *out = v;
}

/* The *_DATA callbacks, checking the polygon's word. */
static void GLAPIENTRY on_begin_data(GLenum type, void *polygon)
{
   printf(" [%d]", polygon ? *(int *)polygon : -1);
   on_begin(type);
}

static void GLAPIENTRY on_vertex_data(void *data, void *polygon)
{
   (void)polygon;
   on_vertex(data);
}

static void GLAPIENTRY on_end_data(void *polygon)
{
   printf(" [%d]", polygon ? *(int *)polygon : -1);
   on_end();
}

static void GLAPIENTRY on_error_data(GLenum code, void *polygon)
{
   printf(" [%d]", polygon ? *(int *)polygon : -1);
   on_error(code);
}

static void GLAPIENTRY on_combine_data(GLdouble coords[3], void *data[4], GLfloat weight[4], void **out,
                                       void *polygon)
{
   printf(" [%d]", polygon ? *(int *)polygon : -1);
   on_combine(coords, data, weight, out);
}

static unsigned long hash_pixels(void)
{
   unsigned long h = 1469598103934665603UL;
   glFinish();
   glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
   for (int i = 0; i < W * H * 4; i++) {
      h ^= pixels[i];
      h *= 1099511628211UL;
   }
   return h;
}

typedef struct {
   const char *name;
   int contours;
   const int *counts;
   const double *xy; /* x, y pairs, contour after contour */
} Shape;

enum { PLAIN = 1, DATA = 2, FLAGS = 4, BOUNDARY = 8, NO_COMBINE = 16, NORMAL_UP = 32, NORMAL_DOWN = 64,
       TILTED = 128 };

static void set_callbacks(GLUtesselator *t, int mode)
{
   int data = mode & DATA;
   gluTessCallback(t, GLU_TESS_BEGIN, data ? NULL : (_GLUfuncptr)on_begin);
   gluTessCallback(t, GLU_TESS_VERTEX, data ? NULL : (_GLUfuncptr)on_vertex);
   gluTessCallback(t, GLU_TESS_END, data ? NULL : (_GLUfuncptr)on_end);
   gluTessCallback(t, GLU_TESS_ERROR, data ? NULL : (_GLUfuncptr)on_error);
   gluTessCallback(t, GLU_TESS_COMBINE, data || (mode & NO_COMBINE) ? NULL : (_GLUfuncptr)on_combine);
   gluTessCallback(t, GLU_TESS_BEGIN_DATA, data ? (_GLUfuncptr)on_begin_data : NULL);
   gluTessCallback(t, GLU_TESS_VERTEX_DATA, data ? (_GLUfuncptr)on_vertex_data : NULL);
   gluTessCallback(t, GLU_TESS_END_DATA, data ? (_GLUfuncptr)on_end_data : NULL);
   gluTessCallback(t, GLU_TESS_ERROR_DATA, data ? (_GLUfuncptr)on_error_data : NULL);
   gluTessCallback(t, GLU_TESS_COMBINE_DATA, data && !(mode & NO_COMBINE) ? (_GLUfuncptr)on_combine_data : NULL);
   gluTessCallback(t, GLU_TESS_EDGE_FLAG, mode & FLAGS ? (_GLUfuncptr)on_edge_flag : NULL);
}

static void run_shape(GLUtesselator *t, const Shape *s, GLenum rule, int mode)
{
   double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
   int n = 0;
   for (int c = 0; c < s->contours; c++)
      n += s->counts[c];
   for (int i = 0; i < n; i++)
      for (int k = 0; k < 2; k++) {
         lo[k] = fmin(lo[k], s->xy[2 * i + k]);
         hi[k] = fmax(hi[k], s->xy[2 * i + k]);
      }
   for (drawing = 0; drawing < 2; drawing++) {
      printf("%s rule %u mode %d%s:\n", s->name, rule, mode, drawing ? " drawn" : "");
      set_callbacks(t, mode);
      gluTessProperty(t, GLU_TESS_WINDING_RULE, rule);
      gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, (mode & BOUNDARY) != 0);
      gluTessNormal(t, 0, 0, mode & NORMAL_UP ? 1 : mode & NORMAL_DOWN ? -1 : 0);
      if (drawing) {
         glClear(GL_COLOR_BUFFER_BIT);
         glMatrixMode(GL_PROJECTION);
         glLoadIdentity();
         glOrtho(lo[0] - 0.05 * (hi[0] - lo[0]), hi[0] + 0.05 * (hi[0] - lo[0]), lo[1] - 0.05 * (hi[1] - lo[1]),
                 hi[1] + 0.05 * (hi[1] - lo[1]), -1e6, 1e6);
         glMatrixMode(GL_MODELVIEW);
         glLoadIdentity();
         if (mode & TILTED)
            glRotatef(30, 1, 1, 0);
      }
      used = 0;
      gluTessBeginPolygon(t, &polygon_tag);
      const double *p = s->xy;
      for (int c = 0; c < s->contours; c++) {
         gluTessBeginContour(t);
         for (int i = 0; i < s->counts[c]; i++, p += 2) {
            double z = mode & TILTED ? 0.3 * p[0] - 0.2 * p[1] : 0;
            Vertex *v = new_vertex(p[0], p[1], z);
            gluTessVertex(t, v->xyz, v);
         }
         gluTessEndContour(t);
      }
      gluTessEndPolygon(t);
      if (drawing)
         printf(" pixels %016lx\n", hash_pixels());
   }
}

/* Shapes. */
static const int square_n[] = {4};
static const double square_xy[] = {0, 0, 1, 0, 1, 1, 0, 1};
static const int ell_n[] = {6};
static const double ell_xy[] = {0, 0, 0, 2, 1, 2, 1, 1, 2, 1, 2, 0};
static const int hole_n[] = {4, 4};
static const double hole_xy[] = {0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 3, 1, 3, 3, 1, 3};
static const int hole_rev_n[] = {4, 4};
static const double hole_rev_xy[] = {0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 1, 3, 3, 3, 3, 1};
/* The Red Book's tess.c: a rectangle with a triangular hole, and its star. */
static const int rb_rect_n[] = {4, 3};
static const double rb_rect_xy[] = {50, 50, 200, 50, 200, 200, 50, 200, 75, 75, 125, 175, 175, 75};
static const int rb_star_n[] = {5};
static const double rb_star_xy[] = {250, 50, 325, 200, 400, 50, 250, 150, 400, 150};
/* tesswind.c's overlapping contours. */
static const int wind_n[] = {4, 4, 4};
static const double wind_xy[] = {-1, 3, 1, 3, 1, -1, -1, -1, -2, 2, 2, 2, 2, 0, -2, 0,
                                 -3, 1, 3, 1, 3, -2, -3, -2};
static const int spiral_n[] = {16};
static const double spiral_xy[] = {4, 0, 0, 4, -4, 0, 0, -4, 3, -1, 1, 3, -3, 1, -1, -3,
                                   2, -2, 2, 2, -2, 2, -2, -2, 1, -1, 1, 1, -1, 1, -1, -1};
static const int dup_n[] = {7, 3};
static const double dup_xy[] = {0, 0, 2, 0, 2, 0, 2, 2, 1, 1, 0, 2, 0, 0, 2, 2, 3, 3, 2, 2};
static const int line_n[] = {4};
static const double line_xy[] = {0, 0, 1, 1, 2, 2, 3, 3};
static const int tiny_n[] = {2, 0, 1};
static const double tiny_xy[] = {0, 0, 1, 1, 2, 0};
static const int touch_n[] = {3, 3, 4};
static const double touch_xy[] = {0, 0, 2, 0, 1, 2, 1, 2, 3, 2, 2, 4, 0.5, 0.5, 1.5, 0.5, 1.5, 1.0, 0.5, 1.0};

static double pentagram_xy[10];
static const int pentagram_n[] = {5};
static double big_xy[2 * 310];
static const int big_n[] = {150, 160};
static double comb_xy[2 * 40];
static const int comb_n[] = {40};

static const Shape shapes[] = {
   {"square", 1, square_n, square_xy},       {"ell", 1, ell_n, ell_xy},
   {"hole", 2, hole_n, hole_xy},             {"hole-reversed", 2, hole_rev_n, hole_rev_xy},
   {"redbook-rect", 2, rb_rect_n, rb_rect_xy}, {"redbook-star", 1, rb_star_n, rb_star_xy},
   {"winding", 3, wind_n, wind_xy},          {"spiral", 1, spiral_n, spiral_xy},
   {"duplicates", 2, dup_n, dup_xy},         {"collinear", 1, line_n, line_xy},
   {"tiny", 3, tiny_n, tiny_xy},             {"touching", 3, touch_n, touch_xy},
   {"pentagram", 1, pentagram_n, pentagram_xy}, {"big", 2, big_n, big_xy},
   {"comb", 1, comb_n, comb_xy},
};

static const GLenum rules[] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                               GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};

static void misuse(GLUtesselator *t)
{
   GLdouble value = -1, xyz[3] = {0, 0, 0};
   set_callbacks(t, PLAIN);
   printf("misuse:");
   gluTessVertex(t, xyz, &pool[0]);
   gluTessEndPolygon(t);
   gluTessBeginPolygon(t, NULL);
   gluTessBeginPolygon(t, NULL);
   gluTessEndContour(t);
   gluTessEndPolygon(t);
   gluTessProperty(t, GLU_TESS_WINDING_RULE, 0.5);
   gluTessProperty(t, GLU_TESS_WINDING_RULE, 7);
   gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY, &value);
   printf(" boundary %g", value);
   gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, 0);
   gluTessProperty(t, GLU_TESS_TOLERANCE, 2);
   gluTessProperty(t, GLU_TESS_TOLERANCE, 0.25);
   gluGetTessProperty(t, GLU_TESS_TOLERANCE, &value);
   printf(" tolerance %g", value);
   gluTessProperty(t, GLU_TESS_TOLERANCE, 0);
   gluTessProperty(t, GL_TRUE, 0);
   gluGetTessProperty(t, GL_TRUE, &value);
   printf(" unknown %g", value);
   gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &value);
   printf(" rule %g", value);
   gluTessCallback(t, GL_TRUE, NULL);
   for (GLenum code = 100150; code <= 100157; code++)
      printf(" [%u %s]", code, gluErrorString(code) ? (const char *)gluErrorString(code) : "null");
   for (GLenum code = 100250; code <= 100288; code++)
      printf(" [%u %s]", code, gluErrorString(code) ? (const char *)gluErrorString(code) : "null");
   xyz[0] = 2e150;
   gluTessBeginPolygon(t, NULL);
   gluTessBeginContour(t);
   gluTessVertex(t, xyz, &pool[0]);
   gluTessEndContour(t);
   gluTessEndPolygon(t);
   printf("\n");
}

/* GLU 1.1's interface, as old programs call it. */
static void glu11(GLUtesselator *t)
{
   set_callbacks(t, PLAIN);
   printf("glu 1.1:");
   used = 0;
   gluBeginPolygon(t);
   for (int i = 0; i < 4; i++) {
      Vertex *v = new_vertex(hole_xy[2 * i], hole_xy[2 * i + 1], 0);
      gluTessVertex(t, v->xyz, v);
   }
   gluNextContour(t, GLU_INTERIOR);
   for (int i = 4; i < 8; i++) {
      Vertex *v = new_vertex(hole_xy[2 * i], hole_xy[2 * i + 1], 0);
      gluTessVertex(t, v->xyz, v);
   }
   gluEndPolygon(t);
}

int main(void)
{
   OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
   static GLubyte buffer[W * H * 4];
   if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
      printf("no context\n");
      return 1;
   }
   glClearColor(0.1f, 0.1f, 0.1f, 1);
   glShadeModel(GL_SMOOTH);
   for (int k = 0; k < 5; k++) {
      double a = 1.5707963267948966 + k * 4 * 3.14159265358979323846 / 5;
      pentagram_xy[2 * k] = cos(a);
      pentagram_xy[2 * k + 1] = sin(a);
   }
   /* A star-shaped outer contour (more than the 100 vertices cached) and a
    * self-crossing inner one. */
   for (int i = 0; i < 150; i++) {
      double a = i * 2 * 3.14159265358979323846 / 150, r = i % 2 ? 10 : 7;
      big_xy[2 * i] = r * cos(a);
      big_xy[2 * i + 1] = r * sin(a);
   }
   for (int i = 0; i < 160; i++) {
      double a = i * 7 * 2 * 3.14159265358979323846 / 160;
      big_xy[300 + 2 * i] = 5 * cos(a) + 0.5 * sin(3 * a);
      big_xy[300 + 2 * i + 1] = 5 * sin(a);
   }
   /* A comb whose teeth cross its spine. */
   for (int i = 0; i < 20; i++) {
      comb_xy[4 * i] = i;
      comb_xy[4 * i + 1] = i % 2 ? 5 : -1;
      comb_xy[4 * i + 2] = i + 0.5;
      comb_xy[4 * i + 3] = i % 3 ? 4 : 0.25 * i;
   }
   GLUtesselator *t = gluNewTess();
   for (size_t s = 0; s < sizeof shapes / sizeof shapes[0]; s++)
      for (size_t r = 0; r < 5; r++)
         run_shape(t, &shapes[s], rules[r], PLAIN);
   for (size_t s = 0; s < sizeof shapes / sizeof shapes[0]; s++) {
      run_shape(t, &shapes[s], GLU_TESS_WINDING_NONZERO, FLAGS);
      run_shape(t, &shapes[s], GLU_TESS_WINDING_ODD, BOUNDARY);
      run_shape(t, &shapes[s], GLU_TESS_WINDING_POSITIVE, DATA);
      run_shape(t, &shapes[s], GLU_TESS_WINDING_ODD, NO_COMBINE);
      run_shape(t, &shapes[s], GLU_TESS_WINDING_ODD, NORMAL_UP);
      run_shape(t, &shapes[s], GLU_TESS_WINDING_NONZERO, NORMAL_DOWN);
      run_shape(t, &shapes[s], GLU_TESS_WINDING_ODD, TILTED);
      run_shape(t, &shapes[s], GLU_TESS_WINDING_ODD, TILTED | FLAGS);
   }
   /* Random contours on small grids: coincident, collinear and crossing
    * vertices everywhere, the sweep's degenerate paths. */
   static double grid_xy[2 * 48];
   static int grid_n[4];
   unsigned seed = 2024;
   for (int round = 0; round < 240; round++) {
      int contours = 1 + round % 4, total = 0, size = 3 + round / 60 * 2;
      for (int c = 0; c < contours; c++) {
         seed = seed * 1103515245u + 12345u;
         grid_n[c] = 3 + (seed >> 16) % 9;
         for (int i = 0; i < grid_n[c]; i++, total++) {
            seed = seed * 1103515245u + 12345u;
            grid_xy[2 * total] = (seed >> 16) % size;
            seed = seed * 1103515245u + 12345u;
            grid_xy[2 * total + 1] = (seed >> 16) % size;
         }
      }
      Shape grid = {"grid", contours, grid_n, grid_xy};
      run_shape(t, &grid, rules[round % 5], round % 3 == 0 ? FLAGS : round % 7 == 0 ? BOUNDARY : PLAIN);
   }
   misuse(t);
   glu11(t);
   gluDeleteTess(t);
   /* Deleting in the middle of a polygon reports what it ends. */
   t = gluNewTess();
   set_callbacks(t, PLAIN);
   printf("delete:");
   gluTessBeginPolygon(t, NULL);
   gluTessBeginContour(t);
   gluDeleteTess(t);
   printf("\n");
   /* Released first: Mesa 22's OSMesaDestroyContext of the current
    * context crashes after these draws. */
   OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
   OSMesaDestroyContext(ctx);
   return 0;
}
