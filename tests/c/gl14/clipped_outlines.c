/* Polygons drawn as outlines (GL_LINE) and as points (GL_POINT) that
 * clipping cuts: only the primitive's own boundary edges are drawn, those
 * that glEdgeFlag leaves on; edges made along the window's borders and the
 * near plane are not, those made by a user clip plane are (Mesa's draw_pipe_clip). */
#include <GL/glut.h>
static void display(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity();
    glColor3f(1, 1, 0);
    /* a quad crossing the right and top borders */
    glBegin(GL_QUADS); glVertex2f(0.2f, 0.2f); glVertex2f(1.5f, 0.3f); glVertex2f(1.4f, 1.6f); glVertex2f(0.3f, 1.2f); glEnd();
    /* a polygon crossing the left border */
    glColor3f(0, 1, 1);
    glBegin(GL_POLYGON); glVertex2f(-1.4f, -0.2f); glVertex2f(-0.5f, -0.6f); glVertex2f(-0.2f, -0.1f); glVertex2f(-0.6f, 0.5f); glVertex2f(-1.3f, 0.4f); glEnd();
    /* a triangle crossing the near plane, in perspective */
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 10);
    glColor3f(1, 0, 1);
    glBegin(GL_TRIANGLES); glVertex3f(0.0f, -0.5f, -1.0f); glVertex3f(0.3f, -0.3f, 0.5f); glVertex3f(-0.3f, -0.35f, 0.5f); glEnd();
    /* a quad strip and triangle fan crossing the bottom */
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1, 1, -1, 1, -1, 1);
    glColor3f(1, 1, 1);
    glBegin(GL_QUAD_STRIP); glVertex2f(0.1f, -1.3f); glVertex2f(0.1f, -0.5f); glVertex2f(0.5f, -1.2f); glVertex2f(0.5f, -0.6f); glVertex2f(0.9f, -1.4f); glVertex2f(0.9f, -0.4f); glEnd();
    glEdgeFlag(GL_FALSE);
    glColor3f(1, 0.5f, 0);
    glBegin(GL_POLYGON); glVertex2f(-0.9f, -0.95f); glEdgeFlag(GL_TRUE); glVertex2f(-0.2f, -1.3f); glVertex2f(-0.1f, -0.7f); glVertex2f(-0.8f, -0.6f); glEnd();
    /* a user clip plane: the edge it creates is drawn (draw_pipe_clip follows NVIDIA) */
    {
        static const GLdouble plane[4] = {1.0, 1.0, 0.0, 0.1};
        glClipPlane(GL_CLIP_PLANE0, plane);
        glEnable(GL_CLIP_PLANE0);
        glColor3f(0.5f, 1, 0.5f);
        glBegin(GL_QUADS); glVertex2f(-0.5f, 0.1f); glVertex2f(0.1f, 0.1f); glVertex2f(0.1f, 0.7f); glVertex2f(-0.5f, 0.7f); glEnd();
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        glPointSize(3);
        glBegin(GL_TRIANGLES); glVertex2f(-0.3f, -0.5f); glVertex2f(0.6f, -0.2f); glVertex2f(-0.2f, 0.05f); glEnd();
        glDisable(GL_CLIP_PLANE0);
        glBegin(GL_QUADS); glVertex2f(0.6f, 0.6f); glVertex2f(1.3f, 0.7f); glVertex2f(1.2f, 0.95f); glVertex2f(0.7f, 0.9f); glEnd();
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    glFlush();
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 200);
    glutCreateWindow("clipped lines");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
