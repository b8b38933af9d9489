/* gerel: freeglut's extensions live in freeglut_std.h. */
#ifndef GEREL_FREEGLUT_EXT_H
#define GEREL_FREEGLUT_EXT_H
#include <GL/freeglut_std.h>
#endif
