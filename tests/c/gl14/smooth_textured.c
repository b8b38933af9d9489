/* Smooth lines and points that are textured (linear, perspective), fogged,
 * blended and alpha-tested: the coverage stage comes after texturing and fog,
 * and the alpha test sees the alpha it made. */
#include <GL/glut.h>
static void display(void) {
    static GLubyte tex[8 * 8 * 4];
    int i;
    for (i = 0; i < 64; i++) { tex[i * 4] = (GLubyte)(i * 4); tex[i * 4 + 1] = (GLubyte)(255 - i * 3); tex[i * 4 + 2] = (i & 1) ? 255 : 40; tex[i * 4 + 3] = 200; }
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(50, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0, 0, -4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_START, 2); glFogf(GL_FOG_END, 8);
    glEnable(GL_LINE_SMOOTH); glEnable(GL_POINT_SMOOTH);
    glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glLineWidth(3);
    glBegin(GL_LINES);
    for (i = 0; i < 10; i++) {
        glTexCoord2f(0, i * 0.1f); glVertex3f(-1.5f, -1.2f + 0.25f * i, 1.0f);
        glTexCoord2f(1, i * 0.1f); glVertex3f(1.5f, -1.0f + 0.2f * i, -3.0f);
    }
    glEnd();
    glPointSize(7);
    glBegin(GL_POINTS);
    for (i = 0; i < 6; i++) { glTexCoord2f(i * 0.15f, 0.5f); glVertex3f(-1.2f + 0.5f * i, 1.3f, -1.0f * i); }
    glEnd();
    glEnable(GL_ALPHA_TEST); glAlphaFunc(GL_GREATER, 0.3f);
    glDisable(GL_TEXTURE_2D);
    glColor4f(1, 0.5f, 0, 1);
    glBegin(GL_LINES); glVertex3f(-1.5f, -1.6f, 0); glVertex3f(1.5f, -1.4f, -2); glEnd();
    glFlush();
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(160, 160);
    glutCreateWindow("smooth textured");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
