/* GLUT menus, for tests/glut_menus.rs: a window with a right-button menu
 * (two entries, a sub-menu, another entry) whose choices repaint it, and
 * every callback printed, so a run on gerel and one on freeglut driven by
 * the same XTEST input can be compared line for line.
 *
 * With the argument "query" it prints what the menu calls answer and exits
 * (no pointer needed: headless, or on a display). */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

static int main_menu, shapes_menu, window;
static float colour[3] = {0.2f, 0.2f, 0.2f};

static void display(void) {
    glClearColor(colour[0], colour[1], colour[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
    printf("display\n");
    fflush(stdout);
}

static void choose(int value) {
    printf("menu %d value %d window %d\n", glutGetMenu(), value, glutGetWindow());
    if (value == 1)
        colour[0] = 1.0f;
    if (value == 2)
        colour[1] = 1.0f;
    if (value == 3)
        colour[2] = 1.0f;
    if (value == 99) {
        fflush(stdout);
        exit(0);
    }
    glutPostRedisplay();
    fflush(stdout);
}

static void status(int s, int x, int y) {
    printf("status %d at %d %d menu %d window %d\n", s, x, y, glutGetMenu(), glutGetWindow());
    fflush(stdout);
}

static void mouse(int button, int state, int x, int y) {
    printf("mouse %d %d at %d %d\n", button, state, x, y);
    fflush(stdout);
}

static void destroyed(void) {
    printf("destroyed menu %d\n", glutGetMenu());
}

static void query(void) {
    int extra = glutCreateMenu(choose);
    glutMenuDestroyFunc(destroyed);
    glutAddMenuEntry("one", 1);
    glutAddMenuEntry("two", 2);
    glutAddMenuEntry("three", 3);
    printf("created %d, current %d, items %d\n", extra, glutGetMenu(), glutGet(GLUT_MENU_NUM_ITEMS));
    glutChangeToMenuEntry(2, "TWO", 22);
    glutChangeToSubMenu(3, "more", shapes_menu);
    glutRemoveMenuItem(1);
    glutRemoveMenuItem(7);
    printf("after changes: items %d\n", glutGet(GLUT_MENU_NUM_ITEMS));
    glutSetMenuData((void *)0x1234);
    glutSetMenu(main_menu);
    printf("current %d, data %p\n", glutGetMenu(), glutGetMenuData());
    glutSetMenu(extra);
    printf("current %d, data %p\n", glutGetMenu(), glutGetMenuData());
    glutSetMenu(1000);
    printf("set to a menu that does not exist: current %d\n", glutGetMenu());
    glutDestroyMenu(extra);
    printf("after destroy: current %d\n", glutGetMenu());
    int later = glutCreateWindow("later");
    printf("a window created after the menus: %d\n", later);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
    glutInitWindowSize(300, 300);
    glutInitWindowPosition(0, 0);
    window = glutCreateWindow("glut_menus");
    glutDisplayFunc(display);
    glutMouseFunc(mouse);
    glutMenuStatusFunc(status);

    shapes_menu = glutCreateMenu(choose);
    glutAddMenuEntry("Sphere", 10);
    glutAddMenuEntry("Teapot", 11);
    main_menu = glutCreateMenu(choose);
    glutAddMenuEntry("Red", 1);
    glutAddMenuEntry("Green", 2);
    glutAddSubMenu("Shapes", shapes_menu);
    glutAddMenuEntry("Blue", 3);
    glutAddMenuEntry("Quit", 99);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    printf("window %d, menus %d %d, items %d\n", window, shapes_menu, main_menu, glutGet(GLUT_MENU_NUM_ITEMS));
    if (argc > 1) {
        query();
        return 0;
    }
    fflush(stdout);
    glutMainLoop();
    return 0;
}
