/* An OSMesa program as users write it: a lit sphere, read back and checked.
 *
 * The sphere (radius 0.9, seen along its axis through glOrtho) has its pole at the
 * image centre with normal (0, 0, 1); the directional light comes from +z, so there
 * N.L = 1 and, with the infinite viewer, N.H = 1. The pole's colour is therefore
 *   scene ambient * material ambient + material diffuse + material specular
 *   = 0.2 * 0.2 + (0.6, 0.3, 0.15) + 0.3 = (0.94, 0.64, 0.49) -> (240, 163, 125)
 * (the light's defaults: ambient 0, diffuse and specular 1). The centre pixel lies
 * half a pixel from the pole, a quarter of the way to the first ring of vertices
 * (2.8 degrees away, colour 0.932 in red), so Gouraud interpolation takes at most one
 * unit off; the tolerance is 2. The corner is the clear colour. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <stdio.h>
#include <stdlib.h>

#define SIZE 128

static int near(int value, int expected) { return abs(value - expected) <= 2; }

int main(void) {
  static const GLfloat light_position[4] = {0.0f, 0.0f, 1.0f, 0.0f};
  static const GLfloat diffuse[4] = {0.6f, 0.3f, 0.15f, 1.0f};
  static const GLfloat specular[4] = {0.3f, 0.3f, 0.3f, 1.0f};
  static unsigned char buffer[SIZE * SIZE * 4];
  unsigned char centre[4], corner[4];
  GLUquadric *quadric;
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  if (!context || !OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, SIZE, SIZE)) {
    fprintf(stderr, "gl_consumer: cannot create an OSMesa context\n");
    return 1;
  }
  glClearColor(0.0f, 0.0f, 0.25f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  quadric = gluNewQuadric();
  gluSphere(quadric, 0.9, 64, 64);
  gluDeleteQuadric(quadric);
  glReadPixels(SIZE / 2, SIZE / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, corner);
  if (glGetError() != GL_NO_ERROR) {
    fprintf(stderr, "gl_consumer: GL error\n");
    return 1;
  }
  printf("gl_consumer: %s, %s; centre (%d, %d, %d, %d), corner (%d, %d, %d, %d)\n",
         (const char *)glGetString(GL_VENDOR), (const char *)glGetString(GL_RENDERER),
         centre[0], centre[1], centre[2], centre[3], corner[0], corner[1], corner[2], corner[3]);
  OSMesaDestroyContext(context);
  if (!near(centre[0], 240) || !near(centre[1], 163) || !near(centre[2], 125) ||
      centre[3] != 255 || corner[0] != 0 || corner[1] != 0 || !near(corner[2], 64)) {
    fprintf(stderr, "gl_consumer: expected centre (240, 163, 125, 255), corner (0, 0, 64, 255)\n");
    return 1;
  }
  return 0;
}
