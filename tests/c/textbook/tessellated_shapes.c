/*
 * tessellated_shapes.c: concave and self-crossing polygons through the GLU
 * tessellator, the way textbook programs use it — GL's own glBegin,
 * glVertex3dv and glEnd handed over as the callbacks and compiled into
 * display lists, a combine callback that interpolates colours where
 * contours cross, the five winding rules side by side over the same
 * overlapping contours, a boundary drawn as line loops, and edge flags
 * hiding the inner edges of an outlined polygon.
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct {
   GLdouble xyz[3];
   GLfloat rgb[3];
} ColouredVertex;

static GLuint lists;
static ColouredVertex made[256];
static int made_count;

static void GLAPIENTRY report(GLenum code)
{
   fprintf(stderr, "tessellation error: %s\n", (const char *)gluErrorString(code));
   exit(1);
}

static void GLAPIENTRY coloured_vertex(void *data)
{
   const ColouredVertex *v = data;
   glColor3fv(v->rgb);
   glVertex3dv(v->xyz);
}

static void GLAPIENTRY combine(GLdouble xyz[3], void *from[4], GLfloat weight[4], void **out)
{
   ColouredVertex *v = &made[made_count++ % 256];
   v->xyz[0] = xyz[0];
   v->xyz[1] = xyz[1];
   v->xyz[2] = xyz[2];
   for (int c = 0; c < 3; c++) {
      v->rgb[c] = 0;
      for (int i = 0; i < 4; i++)
         if (from[i])
            v->rgb[c] += weight[i] * ((ColouredVertex *)from[i])->rgb[c];
   }
   *out = v;
}

static void GLAPIENTRY plain_combine(GLdouble xyz[3], void *from[4], GLfloat weight[4], void **out)
{
   GLdouble *v = &made[made_count++ % 256].xyz[0];
   (void)from;
   (void)weight;
   v[0] = xyz[0];
   v[1] = xyz[1];
   v[2] = xyz[2];
   *out = v;
}

static void contour(GLUtesselator *t, GLdouble (*points)[3], int n)
{
   gluTessBeginContour(t);
   for (int i = 0; i < n; i++)
      gluTessVertex(t, points[i], points[i]);
   gluTessEndContour(t);
}

static GLdouble rect[4][3] = {{20, 20, 0}, {120, 20, 0}, {120, 120, 0}, {20, 120, 0}};
static GLdouble tri[3][3] = {{40, 40, 0}, {70, 100, 0}, {100, 40, 0}};
static ColouredVertex star[5] = {
   {{140, 20, 0}, {1, 0, 0}}, {{190, 120, 0}, {0, 1, 0}}, {{240, 20, 0}, {0, 0, 1}},
   {{140, 85, 0}, {1, 1, 0}}, {{240, 85, 0}, {0, 1, 1}},
};
static GLdouble wind[3][4][3] = {
   {{0, 0, 0}, {30, 0, 0}, {30, 30, 0}, {0, 30, 0}},
   {{10, 10, 0}, {40, 10, 0}, {40, 40, 0}, {10, 40, 0}},
   {{5, 20, 0}, {5, 5, 0}, {20, 5, 0}, {20, 20, 0}},
};
static GLdouble ell[6][3] = {{260, 20, 0}, {260, 120, 0}, {300, 120, 0}, {300, 60, 0}, {380, 60, 0}, {380, 20, 0}};

static void build(void)
{
   static const GLenum rules[5] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                                   GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
   GLUtesselator *t = gluNewTess();
   lists = glGenLists(9);
   gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)glBegin);
   gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)glVertex3dv);
   gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)glEnd);
   gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)report);
   gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)plain_combine);

   glNewList(lists, GL_COMPILE);
   glColor3f(0.9f, 0.6f, 0.2f);
   gluTessBeginPolygon(t, NULL);
   contour(t, rect, 4);
   contour(t, tri, 3);
   gluTessEndPolygon(t);
   glEndList();

   gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)coloured_vertex);
   gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)combine);
   gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
   glNewList(lists + 1, GL_COMPILE);
   gluTessBeginPolygon(t, NULL);
   gluTessBeginContour(t);
   for (int i = 0; i < 5; i++)
      gluTessVertex(t, star[i].xyz, &star[i]);
   gluTessEndContour(t);
   gluTessEndPolygon(t);
   glEndList();

   gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)glVertex3dv);
   gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)plain_combine);
   for (int r = 0; r < 5; r++) {
      gluTessProperty(t, GLU_TESS_WINDING_RULE, rules[r]);
      glNewList(lists + 2 + r, GL_COMPILE);
      gluTessBeginPolygon(t, NULL);
      for (int c = 0; c < 3; c++)
         contour(t, wind[c], 4);
      gluTessEndPolygon(t);
      glEndList();
   }

   gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
   gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
   glNewList(lists + 7, GL_COMPILE);
   gluTessBeginPolygon(t, NULL);
   contour(t, rect, 4);
   contour(t, tri, 3);
   gluTessEndPolygon(t);
   glEndList();

   gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
   gluTessCallback(t, GLU_TESS_EDGE_FLAG, (_GLUfuncptr)glEdgeFlag);
   glNewList(lists + 8, GL_COMPILE);
   gluTessBeginPolygon(t, NULL);
   contour(t, ell, 6);
   gluTessEndPolygon(t);
   glEndList();
   gluDeleteTess(t);
}

static void display(void)
{
   glClear(GL_COLOR_BUFFER_BIT);
   glCallList(lists);
   glCallList(lists + 1);
   glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
   glColor3f(1, 1, 1);
   glCallList(lists + 8);
   glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
   for (int r = 0; r < 5; r++) {
      glPushMatrix();
      glTranslatef(20.0f + 75.0f * r, 150, 0);
      glColor3f(0.3f + 0.15f * r, 0.8f, 1.0f - 0.15f * r);
      glCallList(lists + 2 + r);
      glPopMatrix();
   }
   glPushMatrix();
   glTranslatef(0, 200, 0);
   glColor3f(1, 0.3f, 0.3f);
   glCallList(lists + 7);
   glPopMatrix();
   glFlush();
}

static void reshape(int w, int h)
{
   glViewport(0, 0, w, h);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   gluOrtho2D(0, 400, 0, 330);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
}

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
   glutInitWindowSize(400, 330);
   glutCreateWindow("tessellated shapes");
   glClearColor(0.1f, 0.1f, 0.15f, 0);
   glShadeModel(GL_SMOOTH);
   build();
   glutDisplayFunc(display);
   glutReshapeFunc(reshape);
   glutMainLoop();
   return 0;
}
