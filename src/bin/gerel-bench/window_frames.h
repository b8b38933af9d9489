/* Included before a program's own source by `gerel-bench --window` (see
 * window_frames.c): the program's glutDisplayFunc becomes the timing one.
 * GLUT's own declaration is renamed too, which declares the same signature. */
#define glutDisplayFunc bench_display_func
