/*
 * shadow_map.c — the lecture's shadows with a shadow map: the scene is drawn
 * once from the light (only its depth matters) and that depth image copied
 * into a depth texture; then drawn from the eye with each point's position in
 * the light's view generated as texture coordinates, and the texture's depth
 * comparison (GL_ARB_shadow) darkens what the light cannot see.
 */
#include <GL/glut.h>

#define MAP 256
static GLuint shadow_tex;
static const GLfloat light_pos[] = { 2.5f, 4.0f, 2.0f, 1.0f };

static void scene(void)
{
   glPushMatrix();
   glTranslatef(0.0, 0.4, 0.0);
   glutSolidSphere(0.6, 32, 24);
   glPopMatrix();
   glPushMatrix();
   glTranslatef(-0.9, 0.1, 0.6);
   glutSolidCube(0.5);
   glPopMatrix();
   glNormal3f(0.0, 1.0, 0.0);
   glBegin(GL_QUADS);
   glVertex3f(-3.0, -0.3, 3.0);
   glVertex3f(3.0, -0.3, 3.0);
   glVertex3f(3.0, -0.3, -3.0);
   glVertex3f(-3.0, -0.3, -3.0);
   glEnd();
}

static void light_view(void)
{
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   gluPerspective(50.0, 1.0, 2.0, 10.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
   gluLookAt(light_pos[0], light_pos[1], light_pos[2], 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void init(void)
{
   GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
   glClearColor(0.15, 0.15, 0.2, 0.0);
   glEnable(GL_DEPTH_TEST);
   glEnable(GL_NORMALIZE);
   glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
   glLightfv(GL_LIGHT0, GL_SPECULAR, white);
   glEnable(GL_LIGHT0);
   glMaterialfv(GL_FRONT, GL_SPECULAR, white);
   glMaterialf(GL_FRONT, GL_SHININESS, 40.0);
   glGenTextures(1, &shadow_tex);
   glBindTexture(GL_TEXTURE_2D, shadow_tex);
   glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, MAP, MAP, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, NULL);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
   glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
   glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
}

static void display(void)
{
   GLfloat m[16], plane[4];
   GLenum coord[4] = { GL_S, GL_T, GL_R, GL_Q };
   GLenum gen[4] = { GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q };
   int i, w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);

   /* 1. Depth from the light, offset so lit surfaces do not shadow themselves. */
   glViewport(0, 0, MAP, MAP);
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   light_view();
   glEnable(GL_POLYGON_OFFSET_FILL);
   glPolygonOffset(2.0, 4.0);
   scene();
   glDisable(GL_POLYGON_OFFSET_FILL);
   glBindTexture(GL_TEXTURE_2D, shadow_tex);
   glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, MAP, MAP);

   /* 2. The light's clip space, biased to [0, 1]: world coordinates to map
    * coordinates, as four eye planes given under the camera's view. */
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
   glTranslatef(0.5, 0.5, 0.5);
   glScalef(0.5, 0.5, 0.5);
   gluPerspective(50.0, 1.0, 2.0, 10.0);
   gluLookAt(light_pos[0], light_pos[1], light_pos[2], 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
   glGetFloatv(GL_MODELVIEW_MATRIX, m);

   glViewport(0, 0, w, h);
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   gluPerspective(45.0, (GLfloat) w / (GLfloat) h, 1.0, 20.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
   gluLookAt(0.5, 2.2, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
   for (i = 0; i < 4; i++) {
      plane[0] = m[i];
      plane[1] = m[4 + i];
      plane[2] = m[8 + i];
      plane[3] = m[12 + i];
      glTexGeni(coord[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
      glTexGenfv(coord[i], GL_EYE_PLANE, plane);
      glEnable(gen[i]);
   }
   glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
   glEnable(GL_LIGHTING);
   glEnable(GL_TEXTURE_2D);
   glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
   scene();
   glDisable(GL_TEXTURE_2D);
   glDisable(GL_LIGHTING);
   for (i = 0; i < 4; i++)
      glDisable(gen[i]);
   glFlush();
}

int main(int argc, char **argv)
{
   glutInit(&argc, argv);
   glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
   glutInitWindowSize(500, 500);
   glutInitWindowPosition(100, 100);
   glutCreateWindow(argv[0]);
   init();
   glutDisplayFunc(display);
   glutMainLoop();
   return 0;
}
