/* freeglut's tea set beside its teapot: the solid and wire teacup and
 * teaspoon (and the teapot, whose code they share), lit, in cells of a
 * 256x256 window, the teacup drawn twice at two sizes (freeglut keeps the
 * normals of the first scale); and its Sierpinski sponges, solid and wire,
 * at several levels, offsets and scales. The window's pixels go to argv[1]
 * (RGBA, bottom row first) for tests/teaset.rs to compare with freeglut's. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

#define SIZE 256
static const char *out_path;

static void cell(int i, float angle) {
    glViewport((i % 3) * SIZE / 3, (i / 3) * SIZE / 3, SIZE / 3, SIZE / 3);
    glLoadIdentity();
    glTranslatef(0.f, 0.f, -4.f);
    glRotatef(angle, 1.f, 1.f, 0.f);
}

static void display(void) {
    static const GLfloat light[] = {1.f, 2.f, 3.f, 0.f}, shiny[] = {0.8f, 0.8f, 0.8f, 1.f};
    glClearColor(0.1f, 0.1f, 0.15f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 20.);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, shiny);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.f);
    cell(0, 30.f); glutSolidTeacup(1.6);
    cell(1, 50.f); glutWireTeacup(2.0);
    cell(2, 20.f); glutSolidTeaspoon(2.2);
    cell(3, 70.f); glutWireTeaspoon(2.0);
    cell(4, 40.f); glutSolidTeacup(2.4); /* the normals of the first call's scale */
    cell(5, 25.f); glutSolidTeapot(0.8);
    {
        double centre[3] = {0., 0., 0.}, aside[3] = {0.3, -0.2, 0.1};
        cell(6, 35.f); glutSolidSierpinskiSponge(3, centre, 1.5);
        cell(7, 60.f); glutWireSierpinskiSponge(2, aside, 1.2);
        cell(8, 15.f); glutSolidSierpinskiSponge(0, aside, 1.0);
        glutSolidSierpinskiSponge(-1, centre, 1.0); /* nothing */
    }
    glFinish();
    {
        static unsigned char all[SIZE * SIZE * 4];
        FILE *f = fopen(out_path, "wb");
        glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, all);
        if (!f || fwrite(all, 1, sizeof all, f) != sizeof all) {
            perror(out_path);
            exit(1);
        }
        fclose(f);
    }
    exit(0);
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTPUT.rgba\n", argv[0]);
        return 2;
    }
    out_path = argv[1];
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(SIZE, SIZE);
    glutCreateWindow("tea set");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
