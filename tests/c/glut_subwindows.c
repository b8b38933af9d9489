/*
 * glut_subwindows.c — GLUT sub-windows as freeglut makes them. A 320x240
 * window with sub-windows placed by each rule glutCreateSubWindow has
 * (plain; a negative x counted from the parent's right edge, made before
 * the main loop, when freeglut has not yet learnt the parent's size; a
 * negative x and y and a negative width and height made once it has), one
 * of them with a sub-window of its own that reaches past it (cut at its
 * edges). Each window clears to its own colour and draws a triangle in its
 * own context. Then one sub-window moves, one is hidden, one resized.
 * Each window's glutInitContextFunc callback says when it runs (once,
 * before the first display); glutAppStatusFunc's is never called.
 * Every window's glutGet answers are printed at each step, one line each,
 * for tests/glut_subwindows.rs to compare with freeglut's on Xvfb (and the
 * window's pixels with gerel's headless PNG); "shown" when all is drawn.
 * In a window it then waits to be stopped; headless, GEREL_FRAMES ends it.
 */
#include <GL/freeglut.h>
#include <stdio.h>

#define MAX_WINDOWS 8

static int windows[MAX_WINDOWS], count;
static const float colors[MAX_WINDOWS][3] = {
   { 0.2f, 0.2f, 0.3f }, { 0.8f, 0.2f, 0.2f }, { 0.2f, 0.8f, 0.2f }, { 0.2f, 0.2f, 0.8f },
   { 0.8f, 0.8f, 0.2f }, { 0.2f, 0.8f, 0.8f }, { 0.8f, 0.2f, 0.8f }, { 0.9f, 0.9f, 0.9f },
};
static int displayed[MAX_WINDOWS];

static int slot(int id)
{
   int i;
   for (i = 0; i < count; i++)
      if (windows[i] == id)
         return i;
   return 0;
}

static void display(void)
{
   int i = slot(glutGetWindow());
   glClearColor(colors[i][0], colors[i][1], colors[i][2], 1.0f);
   glClear(GL_COLOR_BUFFER_BIT);
   glColor3f(1.0f - colors[i][0], 1.0f - colors[i][1], 1.0f - colors[i][2]);
   glBegin(GL_TRIANGLES);
   glVertex2f(-0.5f, -0.5f);
   glVertex2f(0.5f, -0.5f);
   glVertex2f(0.0f, 0.5f);
   glEnd();
   glutSwapBuffers();
   if (!displayed[i]) {
      displayed[i] = 1;
      printf("first display of window %d\n", glutGetWindow());
      fflush(stdout);
   }
}

static void reshape(int w, int h)
{
   printf("reshape of window %d: %dx%d\n", glutGetWindow(), w, h);
   fflush(stdout);
   glViewport(0, 0, w, h);
}

static void init_context(void)
{
   printf("init context of window %d\n", glutGetWindow());
   fflush(stdout);
}

static void app_status(int status)
{
   printf("app status %d called\n", status);
}

static void report(const char *when)
{
   int i, current = glutGetWindow();
   for (i = 0; i < count; i++) {
      glutSetWindow(windows[i]);
      printf("%s: window %d at %d,%d size %dx%d parent %d children %d\n", when, windows[i],
             glutGet(GLUT_WINDOW_X), glutGet(GLUT_WINDOW_Y), glutGet(GLUT_WINDOW_WIDTH),
             glutGet(GLUT_WINDOW_HEIGHT), glutGet(GLUT_WINDOW_PARENT), glutGet(GLUT_WINDOW_NUM_CHILDREN));
   }
   glutSetWindow(current);
   fflush(stdout);
}

static int sub_window(int parent, int x, int y, int w, int h)
{
   int id = glutCreateSubWindow(parent, x, y, w, h);
   printf("glutCreateSubWindow(%d, %d, %d, %d, %d) = %d, current %d\n", parent, x, y, w, h, id, glutGetWindow());
   glutDisplayFunc(display);
   glutReshapeFunc(reshape);
   glutInitContextFunc(init_context);
   windows[count++] = id;
   return id;
}

static void step(int stage)
{
   switch (stage) {
   case 1:
      /* The main window's size is known now. */
      sub_window(windows[0], -10, -10, 60, 50);
      sub_window(windows[0], 130, 100, -150, -60);
      report("made later");
      break;
   case 2:
      glutSetWindow(windows[1]);
      glutPositionWindow(20, 120);
      glutSetWindow(windows[3]);
      glutHideWindow();
      glutSetWindow(windows[5]);
      glutReshapeWindow(50, 30);
      break;
   case 3: {
      /* Every window drawn again at its new size (Mesa shows the first
         frame after a resize in the drawable's old size). */
      int i, current = glutGetWindow();
      for (i = 0; i < count; i++) {
         glutSetWindow(windows[i]);
         glutPostRedisplay();
      }
      glutSetWindow(current);
      break;
   }
   case 4:
      report("changed");
      printf("shown\n");
      fflush(stdout);
      return;
   }
   glutTimerFunc(150, step, stage + 1);
}

int main(int argc, char **argv)
{
   int main_window, a;
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
   glutInitWindowSize(320, 240);
   glutInitWindowPosition(0, 0);
   main_window = glutCreateWindow("gerel sub-windows");
   glutDisplayFunc(display);
   glutReshapeFunc(reshape);
   glutInitContextFunc(init_context);
   glutAppStatusFunc(app_status);
   /* Kept: no shader takes freeglut's shapes here (none are drawn). */
   glutSetVertexAttribCoord3(-1);
   glutSetVertexAttribNormal(-1);
   glutSetVertexAttribTexCoord2(-1);
   windows[count++] = main_window;
   a = sub_window(main_window, 10, 10, 100, 80);
   sub_window(main_window, -20, 10, 90, 60);
   sub_window(main_window, 200, 20, 100, 100);
   sub_window(a, 50, 40, 80, 60);
   glutSetWindow(main_window);
   printf("main window: current %d\n", glutGetWindow());
   report("made");
   glutTimerFunc(150, step, 1);
   glutMainLoop();
   return 0;
}
