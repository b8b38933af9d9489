/* gerel: GLUT, freeglut-compatible. */
#ifndef GEREL_GLUT_H
#define GEREL_GLUT_H
#include <GL/freeglut_std.h>
#endif
