/* gerel: freeglut 3.4's user-data callbacks live in freeglut_std.h. */
#ifndef GEREL_FREEGLUT_UCALL_H
#define GEREL_FREEGLUT_UCALL_H
#include <GL/freeglut_std.h>
#endif
