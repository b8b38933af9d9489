/* Jittered antialiasing and motion blur through the accumulation buffer
 * (a GLUT_ACCUM window), as the Red Book's accanti.c and accpersp.c do:
 * each pass drawn with a sub-pixel shift of the projection, accumulated
 * with glAccum(GL_ACCUM, 1/n), returned with glAccum(GL_RETURN, 1); then
 * GL_LOAD, GL_MULT and GL_ADD on a second scene. */
#include <GL/glut.h>

static const float jitter[8][2] = {
    {-0.334818f, 0.435331f}, {0.286438f, -0.393495f}, {0.459462f, 0.141540f}, {-0.414498f, -0.192829f},
    {-0.183790f, 0.082102f}, {-0.079263f, -0.317383f}, {0.102254f, 0.299133f}, {0.164216f, -0.054399f},
};

static void scene(void) {
    static const GLfloat red[4] = {0.9f, 0.2f, 0.1f, 1.0f}, blue[4] = {0.2f, 0.3f, 0.9f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glPushMatrix();
    glTranslatef(-0.6f, 0.0f, 0.0f);
    glutSolidSphere(0.5, 24, 16);
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    glPushMatrix();
    glTranslatef(0.6f, 0.0f, -0.3f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glutSolidCube(0.7);
    glPopMatrix();
}

static void display(void) {
    GLint viewport[4];
    int j;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (j = 0; j < 8; j++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        /* A shift of a fraction of a pixel, in eye units at the near plane. */
        glTranslatef(jitter[j][0] * 2.0f / viewport[2], jitter[j][1] * 2.0f / viewport[3], 0.0f);
        gluPerspective(45.0, (double)viewport[2] / viewport[3], 1.0, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -3.0f);
        scene();
        glAccum(GL_ACCUM, 1.0f / 8.0f);
    }
    glAccum(GL_RETURN, 1.0f);
    /* Motion blur into the lower quarter: a trail of fading copies. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, viewport[2], viewport[3] / 4);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(-1.2f, -1.1f, -3.0f);
    scene();
    glAccum(GL_LOAD, 0.5f);
    for (j = 1; j < 5; j++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glLoadIdentity();
        glTranslatef(-1.2f + 0.3f * j, -1.1f, -3.0f);
        scene();
        glAccum(GL_MULT, 0.7f);
        glAccum(GL_ACCUM, 0.3f);
    }
    glAccum(GL_ADD, 0.05f);
    glAccum(GL_RETURN, 1.2f);
    glDisable(GL_SCISSOR_TEST);
    glFlush();
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_ACCUM);
    glutInitWindowSize(256, 256);
    glutCreateWindow("accumulation");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
