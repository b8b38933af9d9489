/*
 * glut_devices.c — what freeglut's device, game-mode and video-resize
 * functions answer on a machine without joystick, spaceball, dials or tablet
 * and a display whose mode is not switched, the colour-map calls of an
 * RGBA window, and a warning handed to the program's glutInitWarningFunc
 * function: every answer printed, one per
 * line, for tests/glut_devices.rs to compare with freeglut's on Xvfb. The
 * device callbacks must never be called. (The joystick queries come after
 * glutJoystickFunc: freeglut reads through a null pointer before.)
 * First, the display modes glutInitDisplayString makes of a few strings,
 * and what glutGetModeValues offers.
 */
#include <GL/freeglut.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

static void joystick(unsigned int buttons, int x, int y, int z) { printf("joystick called %u %d %d %d\n", buttons, x, y, z); }
static void int3(int a, int b, int c) { printf("device callback called %d %d %d\n", a, b, c); }
static void int2(int a, int b) { printf("device callback called %d %d\n", a, b); }
static void int4(int a, int b, int c, int d) { printf("device callback called %d %d %d %d\n", a, b, c, d); }
static void int5(int a, int b, int c, int d, int e) { printf("device callback called %d %d %d %d %d\n", a, b, c, d, e); }
static void display(void) { }
static void warning_to_stdout(const char *fmt, va_list ap)
{
   printf("warning: ");
   vprintf(fmt, ap);
   printf("\n");
}

static void devices(const char *when)
{
   static const struct { GLenum e; const char *name; } q[] = {
      { GLUT_HAS_KEYBOARD, "HAS_KEYBOARD" }, { GLUT_HAS_MOUSE, "HAS_MOUSE" },
      { GLUT_NUM_MOUSE_BUTTONS, "NUM_MOUSE_BUTTONS" }, { GLUT_HAS_SPACEBALL, "HAS_SPACEBALL" },
      { GLUT_HAS_DIAL_AND_BUTTON_BOX, "HAS_DIAL_AND_BUTTON_BOX" }, { GLUT_HAS_TABLET, "HAS_TABLET" },
      { GLUT_NUM_SPACEBALL_BUTTONS, "NUM_SPACEBALL_BUTTONS" }, { GLUT_NUM_BUTTON_BOX_BUTTONS, "NUM_BUTTON_BOX_BUTTONS" },
      { GLUT_NUM_DIALS, "NUM_DIALS" }, { GLUT_NUM_TABLET_BUTTONS, "NUM_TABLET_BUTTONS" },
      { GLUT_DEVICE_IGNORE_KEY_REPEAT, "DEVICE_IGNORE_KEY_REPEAT" }, { GLUT_DEVICE_KEY_REPEAT, "DEVICE_KEY_REPEAT" },
      { GLUT_OWNS_JOYSTICK, "OWNS_JOYSTICK" }, { GLUT_JOYSTICK_POLL_RATE, "JOYSTICK_POLL_RATE" },
   };
   unsigned i;
   for (i = 0; i < sizeof q / sizeof q[0]; i++)
      printf("%s: glutDeviceGet(GLUT_%s) = %d\n", when, q[i].name, glutDeviceGet(q[i].e));
}

static void game_mode(const char *when)
{
   printf("%s: game mode active %d possible %d size %dx%d depth %d refresh %d changed %d\n", when,
          glutGameModeGet(GLUT_GAME_MODE_ACTIVE), glutGameModeGet(GLUT_GAME_MODE_POSSIBLE),
          glutGameModeGet(GLUT_GAME_MODE_WIDTH), glutGameModeGet(GLUT_GAME_MODE_HEIGHT),
          glutGameModeGet(GLUT_GAME_MODE_PIXEL_DEPTH), glutGameModeGet(GLUT_GAME_MODE_REFRESH_RATE),
          glutGameModeGet(GLUT_GAME_MODE_DISPLAY_CHANGED));
}

static void layers(const char *when)
{
   printf("%s: overlay possible %d, layer in use %d, has overlay %d, transparent index %d, "
          "normal damaged %d, overlay damaged %d\n", when, glutLayerGet(GLUT_OVERLAY_POSSIBLE),
          glutLayerGet(GLUT_LAYER_IN_USE), glutLayerGet(GLUT_HAS_OVERLAY), glutLayerGet(GLUT_TRANSPARENT_INDEX),
          glutLayerGet(GLUT_NORMAL_DAMAGED), glutLayerGet(GLUT_OVERLAY_DAMAGED));
}

int main(int argc, char **argv)
{
   int id;
   glutInit(&argc, argv);
   static const char *strings[] = {
      "rgb double depth", "rgba\tdouble depth>=16 stencil~4 samples=4", "  single   alpha ", "acc", "acca alpha",
      "d", "do", ">=16", "s", "index", "luminance stereo", "borderless aux", "double rgbx depthy", "", "num=2 xvisual=0x21",
      "red>=8 green>=8 blue>=8 conformant slow",
   };
   for (unsigned i = 0; i < sizeof strings / sizeof strings[0]; i++) {
      glutInitDisplayString(strings[i]);
      printf("glutInitDisplayString(\"%s\") -> mode 0x%x\n", strings[i], glutGet(GLUT_INIT_DISPLAY_MODE));
   }
   {
      static const GLenum modes[] = {GLUT_MULTISAMPLE, GLUT_AUX, GLUT_DEPTH};
      for (unsigned i = 0; i < sizeof modes / sizeof modes[0]; i++) {
         int size = -1, *values = glutGetModeValues(modes[i], &size);
         printf("glutGetModeValues(0x%x): %d%s", modes[i], size, values ? ":" : " (null)");
         for (int k = 0; values && k < size; k++)
            printf(" %d", values[k]);
         printf("\n");
         free(values);
      }
   }
   glutInitDisplayMode(GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH);
   glutInitWindowSize(64, 64);
   glutCreateWindow("devices");
   glutDisplayFunc(display);
   devices("start");
   printf("glutDeviceGet(GLUT_HAS_JOYSTICK) = %d\n", glutDeviceGet(GLUT_HAS_JOYSTICK));
   printf("glutDeviceGet(GLUT_OWNS_JOYSTICK) = %d\n", glutDeviceGet(GLUT_OWNS_JOYSTICK));
   glutIgnoreKeyRepeat(1);
   glutSetKeyRepeat(GLUT_KEY_REPEAT_OFF);
   glutJoystickFunc(joystick, 100);
   devices("after joystick func");
   printf("glutDeviceGet(GLUT_JOYSTICK_BUTTONS) = %d\n", glutDeviceGet(GLUT_JOYSTICK_BUTTONS));
   printf("glutDeviceGet(GLUT_JOYSTICK_AXES) = %d\n", glutDeviceGet(GLUT_JOYSTICK_AXES));
   glutForceJoystickFunc();
   printf("joystick 0: not working %d, axes %d, buttons %d\n", glutJoystickNotWorking(0),
          glutJoystickGetNumAxes(0), glutJoystickGetNumButtons(0));
   printf("joystick 1: dead band %g saturation %g\n", glutJoystickGetDeadBand(1, 2), glutJoystickGetSaturation(1, 2));
   glutJoystickSetDeadBand(1, 2, 0.25f);
   glutJoystickSetSaturation(1, 2, 0.75f);
   printf("joystick 1 set: dead band %g saturation %g\n", glutJoystickGetDeadBand(1, 2), glutJoystickGetSaturation(1, 2));
   {
      float axes[16] = { 7 };
      glutJoystickGetMinRange(0, axes);
      glutJoystickGetMaxRange(0, axes);
      glutJoystickGetCenter(0, axes);
      glutJoystickSetCenter(0, axes);
      printf("joystick 0 ranges copied: %g\n", axes[0]);
   }
   glutSpaceballMotionFunc(int3);
   glutSpaceballRotateFunc(int3);
   glutSpaceballButtonFunc(int2);
   glutButtonBoxFunc(int2);
   glutDialsFunc(int2);
   glutTabletMotionFunc(int2);
   glutTabletButtonFunc(int4);
   glutMultiEntryFunc(int2);
   glutMultiButtonFunc(int5);
   glutMultiMotionFunc(int3);
   glutMultiPassiveFunc(int3);
   glutMainLoopEvent();
   glutMainLoopEvent();

   game_mode("default");
   glutGameModeString("640x480:16@60");
   game_mode("640x480:16@60");
   printf("enter 640x480: %d\n", glutEnterGameMode());
   game_mode("after a failed enter");
   glutGameModeString("1920x1080");
   game_mode("1920x1080");
   id = glutEnterGameMode();
   printf("enter 1920x1080: window %d, current %d\n", id, glutGetWindow());
   game_mode("entered");
   glutDisplayFunc(display);
   glutMainLoopEvent();
   glutLeaveGameMode();
   glutMainLoopEvent();
   game_mode("left");
   printf("video resize possible %d, in use %d\n", glutVideoResizeGet(GLUT_VIDEO_RESIZE_POSSIBLE),
          glutVideoResizeGet(GLUT_VIDEO_RESIZE_IN_USE));
   glutSetupVideoResizing();
   glutVideoResize(0, 0, 10, 10);
   glutVideoPan(0, 0, 10, 10);
   glutStopVideoResizing();
   glutSetColor(5, 1.0f, 0.5f, 0.25f);
   printf("colour map of an RGBA window: %g %g %g\n", glutGetColor(5, GLUT_RED), glutGetColor(0, GLUT_BLUE),
          glutGetColor(300, GLUT_GREEN));
   glutCopyColormap(1);
   /* Overlays: none is possible, so establishing one changes no answer. */
   layers("before an overlay");
   glutOverlayDisplayFunc(display);
   glutEstablishOverlay();
   glutUseLayer(GLUT_OVERLAY);
   glutShowOverlay();
   glutPostOverlayRedisplay();
   glutPostWindowOverlayRedisplay(1);
   glutMainLoopEvent();
   layers("after glutEstablishOverlay");
   glutHideOverlay();
   glutUseLayer(GLUT_NORMAL);
   glutRemoveOverlay();
   /* A warning through the program's function, then on stderr again. */
   glutInitWarningFunc(warning_to_stdout);
   printf("gamemode get 12345: %d\n", glutGameModeGet(12345));
   printf("layer get 12345: %d\n", glutLayerGet(12345));
   glutInitWarningFunc(NULL);
   printf("unknown device query: %d\n", glutDeviceGet(0x7777));
   fflush(stdout);
   return 0;
}
