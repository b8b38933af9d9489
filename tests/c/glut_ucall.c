/*
 * glut_ucall.c: freeglut 3.4's user-data callbacks. Each *Ucall setter is
 * given a pointer of its own; every callback that runs prints the number
 * it points to (the first time), so the pointer is shown to come back with
 * the right callback: display, reshape, idle, timer, the warning function,
 * a menu's destroy callback (the menu destroyed in the timer). The others
 * are set and must not run. (The close callback is left out: freeglut calls
 * it when it destroys a window, at glutDestroyWindow and as the main loop
 * returns, which gerel's GLUT does not yet.)
 */
#include <GL/freeglut.h>
#include <stdarg.h>
#include <stdio.h>

static int tags[16] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15 };
static int displayed, reshaped, idled, menu_id;

static void display(void *data)
{
   if (!displayed++)
      printf("display, data %d\n", *(int *)data);
   glClear(GL_COLOR_BUFFER_BIT);
   glFlush();
}

static void reshape(int w, int h, void *data)
{
   if (!reshaped++)
      printf("reshape %dx%d, data %d\n", w, h, *(int *)data);
   glViewport(0, 0, w, h);
}

static void idle(void *data)
{
   if (!idled++)
      printf("idle, data %d\n", *(int *)data);
}

static void timer(int value, void *data)
{
   printf("timer %d, data %d\n", value, *(int *)data);
   glutDestroyMenu(menu_id);
   printf("menu gone\n");
   glutLeaveMainLoop();
}

static void warning(const char *fmt, va_list ap, void *data)
{
   printf("warning, data %d: ", *(int *)data);
   vprintf(fmt, ap);
   printf("\n");
}

static void menu(int value, void *data) { printf("menu %d called, data %d\n", value, *(int *)data); }
static void menu_destroyed(void *data) { printf("menu destroyed, data %d\n", *(int *)data); }
static void menu_status(int status, int x, int y, void *data) { printf("menu status called %d\n", *(int *)data); }
static void keyboard(unsigned char key, int x, int y, void *data) { printf("keyboard called %d\n", *(int *)data); }
static void int3(int a, int b, int c, void *data) { printf("int3 callback called %d\n", *(int *)data); }
static void int2(int a, int b, void *data) { printf("int2 callback called %d\n", *(int *)data); }
static void int4(int a, int b, int c, int d, void *data) { printf("int4 callback called %d\n", *(int *)data); }
static void int1(int a, void *data) { printf("int1 callback called %d\n", *(int *)data); }
static void joystick(unsigned int b, int x, int y, int z, void *data) { printf("joystick called %d\n", *(int *)data); }

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_RGBA | GLUT_SINGLE);
   glutInitWindowSize(48, 32);
   glutInitWarningFuncUcall(warning, &tags[9]);
   glutCreateWindow("ucall");
   glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
   glutDisplayFuncUcall(display, &tags[1]);
   glutReshapeFuncUcall(reshape, &tags[2]);
   glutIdleFuncUcall(idle, &tags[3]);
   glutTimerFuncUcall(100, timer, 42, &tags[4]);
   glutKeyboardFuncUcall(keyboard, &tags[6]);
   glutSpecialFuncUcall(int3, &tags[6]);
   glutMouseFuncUcall(int4, &tags[6]);
   glutMotionFuncUcall(int2, &tags[6]);
   glutPassiveMotionFuncUcall(int2, &tags[6]);
   glutEntryFuncUcall(int1, &tags[6]);
   glutJoystickFuncUcall(joystick, 100, &tags[6]);
   glutSpaceballMotionFuncUcall(int3, &tags[6]);
   glutDialsFuncUcall(int2, &tags[6]);
   glutMenuStatusFuncUcall(menu_status, &tags[6]);
   int m = menu_id = glutCreateMenuUcall(menu, &tags[7]);
   glutAddMenuEntry("entry", 1);
   glutMenuDestroyFuncUcall(menu_destroyed, &tags[8]);
   printf("menu %d created\n", m);
   printf("game mode get 12345: %d\n", glutGameModeGet(12345));
   glutMainLoop();
   printf("main loop left\n");
   printf("done\n");
   fflush(stdout);
   return 0;
}
