/* GLUT_DOUBLE as GL says: drawing goes to the back buffer and shows at
 * glutSwapBuffers; glFlush alone shows nothing; GL_FRONT drawing shows at
 * glFlush. Prints what it can query; the test reads the PNG gerel wrote. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static void display(void) {
    GLint v = -1;
    glGetIntegerv(GL_DOUBLEBUFFER, &v);
    printf("GL_DOUBLEBUFFER %d\n", v);
    glGetIntegerv(GL_DRAW_BUFFER, &v);
    printf("GL_DRAW_BUFFER 0x%x\n", v);
    glClearColor(1, 0, 0, 1); /* red into the back buffer, then shown */
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
    glClearColor(0, 1, 0, 1); /* green into the back buffer: never swapped */
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    glDrawBuffer(GL_FRONT); /* blue into the front, top-left quarter: shown at glFlush */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 16, 16, 16);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glFlush();
    printf("error 0x%x\n", glGetError());
    fflush(stdout);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(32, 32);
    glutCreateWindow("double");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
