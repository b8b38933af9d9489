/* gerel: freeglut's full API. */
#ifndef GEREL_FREEGLUT_H
#define GEREL_FREEGLUT_H
#include <GL/freeglut_std.h>
#include <GL/freeglut_ext.h>
#endif
