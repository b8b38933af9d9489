/* Frame timing for a GLUT program in a real window, the same code on either
 * side (gerel through `gerel dropin`, or Mesa + freeglut): gerel-bench
 * compiles the program unchanged with `-include window_frames.h`, which
 * renames its glutDisplayFunc to bench_display_func below, and links this
 * file in.
 *
 * A frame is what the window shows: the program's display callback (its
 * glutSwapBuffers or glFlush, so the present, included), then glFinish. After
 * BENCH_WARMUP frames (the window mapped and settled), BENCH_FRAMES frames
 * are timed; each frame's nanoseconds are printed as `window-frame N`, then
 * the program exits. The next frame is posted after each, so programs that
 * draw only on demand run continuously as well.
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static void (*program_display)(void);
static int frames_seen;
static int warmup = 20;
static int timed = 200;

static long long now_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (long long)t.tv_sec * 1000000000LL + t.tv_nsec;
}

static void timed_display(void) {
    long long start = now_ns();
    program_display();
    glFinish();
    long long took = now_ns() - start;
    frames_seen++;
    if (frames_seen > warmup) {
        printf("window-frame %lld\n", took);
        fflush(stdout);
    }
    if (frames_seen >= warmup + timed)
        exit(0);
    glutPostRedisplay();
}

void bench_display_func(void (*display)(void)) {
    const char *w = getenv("BENCH_WARMUP"), *n = getenv("BENCH_FRAMES");
    if (w)
        warmup = atoi(w);
    if (n)
        timed = atoi(n);
    program_display = display;
    glutDisplayFunc(display ? timed_display : NULL);
}
