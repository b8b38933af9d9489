/* Antialiased lines and points (GL_LINE_SMOOTH, GL_POINT_SMOOTH) with the
 * usual blending: a fan of lines of several widths at every angle, short
 * and stippled lines, a wireframe icosahedron in perspective, lines cut by
 * the window's border, smooth points of several sizes (llvmpipe's are
 * hard-edged discs), and both without blending. */
#include <GL/glut.h>
#include <math.h>

static void fan(float cx, float cy, float width) {
    int i;
    glLineWidth(width);
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        float a = (float)i * 0.2618f + 0.05f;
        glColor4f(1.0f, 0.5f + 0.04f * i, 0.2f, 1.0f);
        glVertex2f(cx + 4.0f * cosf(a), cy + 4.0f * sinf(a));
        glColor4f(0.2f, 0.6f, 1.0f, 0.8f);
        glVertex2f(cx + 30.0f * cosf(a), cy + 30.0f * sinf(a));
    }
    glEnd();
}

static void display(void) {
    static const float ico[12][3] = {
        {-0.526f, 0.0f, 0.851f}, {0.526f, 0.0f, 0.851f}, {-0.526f, 0.0f, -0.851f}, {0.526f, 0.0f, -0.851f},
        {0.0f, 0.851f, 0.526f}, {0.0f, 0.851f, -0.526f}, {0.0f, -0.851f, 0.526f}, {0.0f, -0.851f, -0.526f},
        {0.851f, 0.526f, 0.0f}, {-0.851f, 0.526f, 0.0f}, {0.851f, -0.526f, 0.0f}, {-0.851f, -0.526f, 0.0f}};
    static const int faces[20][3] = {
        {0, 4, 1}, {0, 9, 4}, {9, 5, 4}, {4, 5, 8}, {4, 8, 1}, {8, 10, 1}, {8, 3, 10}, {5, 3, 8}, {5, 2, 3}, {2, 7, 3},
        {7, 10, 3}, {7, 6, 10}, {7, 11, 6}, {11, 0, 6}, {0, 1, 6}, {6, 1, 10}, {9, 0, 11}, {9, 11, 2}, {9, 2, 5}, {7, 2, 11}};
    int i;
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_POINT_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    fan(35, 220, 1.0f);
    fan(105, 220, 2.5f);
    fan(175, 220, 6.0f);
    /* Short, degenerate and stippled lines, a flat-shaded strip. */
    glLineWidth(1.0f);
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        glVertex2f(215.0f + 0.3f * i, 240.0f - 4.0f * i);
        glVertex2f(215.3f + 0.45f * i * i, 240.2f - 4.0f * i);
    }
    glEnd();
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0f0f);
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    glVertex2f(10, 150); glVertex2f(120, 180); glVertex2f(240, 150);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glShadeModel(GL_FLAT);
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 0); glVertex2f(10, 120); glColor3f(0, 1, 0); glVertex2f(60, 140); glColor3f(0, 0, 1); glVertex2f(40, 100);
    glEnd();
    glShadeModel(GL_SMOOTH);
    /* Crossing the window's border. */
    glLineWidth(3.0f);
    glColor4f(1, 1, 0, 1);
    glBegin(GL_LINES);
    glVertex2f(-20, 60); glVertex2f(40, 90);
    glVertex2f(250, 10); glVertex2f(270, 40);
    glEnd();
    /* Points: sizes 1, 2, 3, 6.5 and 11, blended and not. */
    {
        static const float sizes[5] = {1.0f, 2.0f, 3.0f, 6.5f, 11.0f};
        for (i = 0; i < 5; i++) {
            glPointSize(sizes[i]);
            glBegin(GL_POINTS);
            glColor4f(0.9f, 0.9f, 0.3f, 0.7f);
            glVertex2f(80.0f + 22.0f * i, 120.0f);
            glColor4f(0.3f, 0.9f, 0.9f, 1.0f);
            glVertex2f(80.3f + 22.0f * i, 100.6f);
            glEnd();
        }
        glDisable(GL_BLEND);
        for (i = 0; i < 5; i++) {
            glPointSize(sizes[i]);
            glBegin(GL_POINTS);
            glColor3f(1.0f, 0.4f, 0.8f);
            glVertex2f(80.5f + 22.0f * i, 80.5f);
            glEnd();
        }
        glLineWidth(2.0f);
        glBegin(GL_LINES);
        glColor3f(0.5f, 1.0f, 0.5f);
        glVertex2f(200, 130); glVertex2f(250, 70);
        glEnd();
        glEnable(GL_BLEND);
    }
    /* A wireframe icosahedron in perspective, with depth. */
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glViewport(0, 0, 128, 128);
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.5f);
    glRotatef(25.0f, 1.0f, 0.6f, 0.2f);
    glLineWidth(1.5f);
    for (i = 0; i < 20; i++) {
        glColor4f(0.4f + 0.03f * i, 0.9f, 0.6f, 1.0f);
        glBegin(GL_LINE_LOOP);
        glVertex3fv(ico[faces[i][0]]);
        glVertex3fv(ico[faces[i][1]]);
        glVertex3fv(ico[faces[i][2]]);
        glEnd();
    }
    glPointSize(4.0f);
    glColor4f(1.0f, 0.3f, 0.3f, 1.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++) glVertex3fv(ico[i]);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glViewport(0, 0, 256, 256);
    glFlush();
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("smooth lines and points");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
