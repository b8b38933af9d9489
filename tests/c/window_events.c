/* A GLUT program for the window tests: a lit sphere, and one line on stdout
 * per callback with its arguments, so the test can check that the X server's
 * events reach the right callbacks with the right values. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

static void say(const char *what, int a, int b, int c, int d)
{
    printf("%s %d %d %d %d\n", what, a, b, c, d);
    fflush(stdout);
}

static void display(void)
{
    static const GLfloat white[] = {1, 1, 1, 1}, position[] = {2, 4, 6, 1};
    glClearColor(0.1f, 0.2f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 50);
    glutSolidSphere(1.0, 20, 16);
    glutSwapBuffers();
    say("display", glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT), 0, 0);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10, 10);
    else
        glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    say("reshape", w, h, 0, 0);
}

static void wheel(int wheel, int direction, int x, int y) { say("wheel", wheel, direction, x, y); }
static void position(int x, int y) { say("position", x, y, 0, 0); }
static void status(int state) { say("status", state, 0, 0, 0); }

/* Keys that call GLUT back: w registers a wheel callback, p moves the window,
 * f toggles full screen, m warps the pointer, c hides the cursor. */
static void keyboard(unsigned char key, int x, int y)
{
    say("keyboard", key, x, y, glutGetModifiers());
    switch (key) {
    case 'w': glutMouseWheelFunc(wheel); break;
    case 'p': glutPositionWindow(30, 40); break;
    case 'f': glutFullScreenToggle(); break;
    case 'm': glutWarpPointer(5, 6); break;
    case 'c':
        glutSetCursor(GLUT_CURSOR_NONE);
        say("cursor", glutGet(GLUT_WINDOW_CURSOR), 0, 0, 0);
        break;
    }
}
static void keyboard_up(unsigned char key, int x, int y) { say("keyboard_up", key, x, y, glutGetModifiers()); }
static void special(int key, int x, int y) { say("special", key, x, y, glutGetModifiers()); }
static void special_up(int key, int x, int y) { say("special_up", key, x, y, glutGetModifiers()); }
static void mouse(int button, int state, int x, int y) { say("mouse", button, state, x, y); }
static void motion(int x, int y) { say("motion", x, y, 0, 0); }
static void passive(int x, int y) { say("passive", x, y, 0, 0); }
static void entry(int state) { say("entry", state, 0, 0, 0); }
static void closed(void) { say("close", glutGetWindow(), 0, 0, 0); }

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    /* The size may be given as two arguments (the headless reference of a resized window). */
    glutInitWindowSize(argc > 2 ? atoi(argv[1]) : 200, argc > 2 ? atoi(argv[2]) : 150);
    glutInitWindowPosition(10, 20);
    glutCreateWindow("gerel window test");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutKeyboardUpFunc(keyboard_up);
    glutSpecialFunc(special);
    glutSpecialUpFunc(special_up);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passive);
    glutEntryFunc(entry);
    glutCloseFunc(closed);
    glutPositionFunc(position);
    glutWindowStatusFunc(status);
    {
        static int data;
        glutSetWindowData(&data);
        say("queries", glutGetWindowData() == &data, glutGetProcAddress("glBegin") == (GLUTproc)glBegin,
            glutExtensionSupported("GL_EXT_rescale_normal"), glutExtensionSupported("GL_EXT_rescale"));
    }
    glutMainLoop();
    return 0;
}
